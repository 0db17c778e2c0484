#pragma once
// A YAML document as a plain tree, built from yaml-cpp's parser events with the limits of
// yaml_guard.hpp: every node keeps its position and its source (file or --set override), a
// quoted scalar is known to be a string, duplicate keys are reported, aliases are expanded
// against a node budget, and the tree is never shared, so overrides can edit it in place.

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/yaml_guard.hpp"

namespace ramp::sim::yaml {

struct Node {
  enum class Kind { null, scalar, seq, map };
  Kind kind{Kind::null};
  std::string value;              ///< scalar text
  bool quoted{false};             ///< quoted or block scalar: a string, never a number or a bool
  Mark mark;                      ///< where the node starts
  std::vector<Node> items;        ///< list items, or map values (in the order of `keys`)
  std::vector<std::string> keys;  ///< map keys, unique
  std::vector<Mark> key_marks;    ///< where each key is

  /// The value of a map key, or nullptr (also when this is not a map).
  const Node* find(const std::string& key) const;
  Node* find(const std::string& key);
  /// Index of a map key, or -1.
  int index_of(const std::string& key) const;
};

/// "map", "list", "scalar" or "null".
const char* kind_name(Node::Kind k);

struct ParseResult {
  std::optional<Node> root;       ///< absent for an empty document or when parsing failed
  std::vector<Problem> problems;  ///< empty when the text is a well-formed document within limits
};

/// Parse one YAML document. Never throws; problems carry `source` in their marks and in the nodes.
ParseResult parse(const std::string& text, const Limits& limits = {}, int source = 0);

/// Set `source` on every mark of a tree and add `column_offset` to the columns of its first line.
void relocate(Node& n, int source, int column_offset);

}  // namespace ramp::sim::yaml
