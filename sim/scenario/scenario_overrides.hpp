#pragma once
// `--set KEY=VALUE` overrides: a dotted path into the scenario document (indices from 0) and a
// YAML value, put into the parsed tree before it is checked, so they are checked like the file.

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/format_tree.hpp"
#include "sim/scenario/yaml_tree.hpp"

namespace ramp::sim {

struct Override {
  std::string text;                ///< "KEY=VALUE" as given
  int index{1};                    ///< 1-based position among the overrides: the LINE of its messages
  std::vector<std::string> path;   ///< KEY split at '.'
  std::vector<int> columns;        ///< 0-based column of each path segment in `text`
  yaml::Node value;                ///< VALUE parsed as YAML; marks carry source = index
};

/// Parse the `index`-th override (1-based). A malformed one (no '=', an empty path segment,
/// a VALUE that is not YAML) adds problems with source = index and gives nothing.
std::optional<Override> parse_override(const std::string& text, int index, std::vector<yaml::Problem>& problems);

/// Parse every override, the k-th with source k + 1; the malformed ones add problems and are left out.
std::vector<Override> parse_overrides(const std::vector<std::string>& texts, std::vector<yaml::Problem>& problems);

/// Put the override's value into `root` (a map of `block`'s keys, the scenario document by
/// default, called `root_name` in messages) at its path, creating absent maps that the format
/// allows. A path outside the format (unknown key, index out of range, a part of a scalar)
/// adds a problem and leaves `root` unchanged.
bool apply_override(yaml::Node& root, const Override& o, std::vector<yaml::Problem>& problems,
                    const format::Block& block = format::root(), const std::string& root_name = "the top level");

}  // namespace ramp::sim
