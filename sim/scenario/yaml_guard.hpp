#pragma once
// A cheap scan of YAML text BEFORE it reaches yaml-cpp: refuses input that is too big, not text
// (NUL bytes, control characters, invalid UTF-8), indented with tabs, or nested so deeply that a
// recursive parser would exhaust its stack. It never recurses and runs in one pass over the text.

#include <cstddef>
#include <optional>
#include <string>

namespace ramp::sim::yaml {

/// A position in a text, 0-based (as yaml-cpp counts); `source` 0 is the file, k > 0 the k-th --set.
struct Mark {
  int line{0};
  int column{0};
  int source{0};
};

/// A problem found in a text, at a 0-based position.
struct Problem {
  Mark mark;
  std::string message;
};

/// Limits on a YAML document, checked before and while it is parsed.
struct Limits {
  std::size_t max_bytes{1u << 20};           ///< size of the text [bytes] (1 MiB)
  int max_depth{64};                         ///< nesting of maps and lists
  std::size_t max_nodes{100000};             ///< nodes after expanding aliases
  std::size_t max_expanded_bytes{4u << 20};  ///< scalar text after expanding aliases [bytes]
};

/// The first problem of `text` that makes it unsafe or pointless to parse, if any.
/// The nesting depth is estimated conservatively from brackets, indentation levels and
/// compact "- " entries; the tree builder (yaml_tree.hpp) checks the exact depth as well.
std::optional<Problem> prescan(const std::string& text, const Limits& limits);

}  // namespace ramp::sim::yaml
