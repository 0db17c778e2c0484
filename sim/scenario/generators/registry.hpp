#pragma once
// The families of generated scenes by name, and the `gen:FAMILY[:KNOB=VALUE,...]` form that
// names a generated scene wherever a scenario file may stand (`ramp batch`).

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario/format_tree.hpp"
#include "sim/scenario/generators/family.hpp"

namespace ramp::sim::gen {

struct Family {
  const char* name;  ///< e.g. "crowd"
  const char* doc;   ///< one line
  const format::Block& (*knobs)();
  /// The scene of a seed with knobs set by "KNOB=VALUE" texts; their errors name `label` as FILE.
  Generated (*generate)(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label);
};

/// Every family, in the order of the documentation.
const std::vector<Family>& families();
/// The family of that name, or nullptr.
const Family* find_family(const std::string& name);
/// "crossing, head-on, ..."
std::string family_names();

/// A generated scene named as `gen:FAMILY` or `gen:FAMILY:KNOB=VALUE,KNOB=VALUE`.
struct GenSpec {
  std::string text;               ///< as given
  const Family* family{nullptr};
  std::vector<std::string> sets;  ///< "KNOB=VALUE" each
};
constexpr const char* kGenPrefix = "gen:";
bool is_gen_spec(const std::string& text);
/// False, saying why, when the family is unknown or the options are malformed (the knobs'
/// values are checked when a scene is generated).
bool parse_gen_spec(const std::string& text, GenSpec& out, std::string& why);

/// Every family with its knobs as Markdown: the block "generators" of scenarios/README.md.
std::string families_markdown();
/// The same as plain text for `ramp generate --list`.
std::string families_text();

}  // namespace ramp::sim::gen
