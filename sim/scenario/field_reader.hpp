#pragma once
// Reading one value of a scenario document: a number, an integer, a flag, text, a list of
// numbers, with FILE:LINE:COLUMN messages naming the value by its dotted path. Collects the
// load's errors (at most kMaxErrors).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/scenario/format_tree.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/yaml_tree.hpp"

namespace ramp::sim::format {

constexpr std::size_t kMaxErrors = 50;  ///< errors reported in one pass, the last one saying so

/// Thrown when kMaxErrors are reached: the load stops there.
struct TooManyErrors {};

/// A value in a map, with the position to report when it is absent or empty.
struct Field {
  const yaml::Node* node{nullptr};  ///< nullptr: absent
  yaml::Mark key_mark;              ///< the key, or the map when absent
  std::string path;                 ///< dotted path, e.g. robot.limits.v
};

std::string dotted(const std::string& path, const std::string& key);
std::string dotted(const std::string& path, std::size_t i);
/// A scalar's text for a message: quoted, shortened.
std::string shown(const std::string& s);
/// "a list", "a map", "an empty value", "'text'", "the string 'text'".
std::string describe(const yaml::Node& n);

/// Collects LoadErrors and reads values, reporting what is wrong.
class Checker {
 public:
  /// `overrides` name the --set values in messages; their FILE is `override_file`.
  Checker(std::string file, std::vector<std::string> overrides, std::string override_file = "--set");

  std::vector<LoadError> errors;

  void error(const yaml::Mark& m, const std::string& message);
  void problem(const yaml::Problem& p) { error(p.mark, p.message); }
  LoadError make(const yaml::Mark& m, std::string message) const;

  /// Where to report a problem with a field's value.
  static yaml::Mark at(const Field& f);
  static Field get(const Field& map, const std::string& key);
  static Field item(const Field& list, std::size_t i);
  /// "PATH: ", or "" at the top level.
  static std::string name(const Field& f) { return f.path.empty() ? "" : f.path + ": "; }
  static SourceMark source_mark(const yaml::Mark& m);

  /// A map whose keys are all keys of `block`; false (after an error) if it is not a map.
  /// With `empty_ok`, an empty value (`planner:` with nothing) is taken as absent.
  bool map(const Field& f, const Block& block, const std::string& what, bool empty_ok = false);
  bool required(const Field& f, const std::string& in);

  /// A number within `bound` (absent: false, no error).
  bool number(const Field& f, double& out, const Bound& bound = {});
  /// An integer in [lo, hi].
  bool integer_in(const Field& f, int& out, double lo, double hi);
  /// A non-negative 64-bit integer.
  bool unsigned_integer(const Field& f, std::uint64_t& out);
  bool boolean(const Field& f, bool& out);
  bool text(const Field& f, std::string& out);
  /// A list of `min_n` to `max_n` numbers, each within `bound`.
  bool numbers(const Field& f, std::vector<double>& out, std::size_t min_n, std::size_t max_n, const Bound& bound,
               const std::string& what);
  bool pair(const Field& f, std::array<double, 2>& out, const Bound& bound, const std::string& what);
  /// A range [min, max] with min <= max.
  bool range(const Field& f, std::array<double, 2>& out, const Bound& bound, const std::string& what);

 private:
  std::string file_;
  std::vector<std::string> overrides_;
  std::string override_file_;
};

}  // namespace ramp::sim::format
