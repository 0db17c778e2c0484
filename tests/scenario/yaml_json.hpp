#pragma once
// A YAML document as JSON, its scalars typed as the loader reads them (YAML 1.2 core schema,
// strictly: a quoted scalar is text), so a JSON Schema validator sees what the loader sees.
// Non-finite numbers (.inf, .nan) have no JSON form and stay text.

#include <string>

#include <nlohmann/json.hpp>

#include "sim/scenario/scalar.hpp"
#include "sim/scenario/yaml_tree.hpp"

namespace ramp::sim::test {

inline nlohmann::ordered_json to_json(const yaml::Node& n) {
  using format::Parsed;
  switch (n.kind) {
    case yaml::Node::Kind::null: return nullptr;
    case yaml::Node::Kind::seq: {
      nlohmann::ordered_json a = nlohmann::ordered_json::array();
      for (const auto& i : n.items) a.push_back(to_json(i));
      return a;
    }
    case yaml::Node::Kind::map: {
      nlohmann::ordered_json o = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < n.keys.size(); ++i) o[n.keys[i]] = to_json(n.items[i]);
      return o;
    }
    case yaml::Node::Kind::scalar: break;
  }
  if (n.quoted) return n.value;
  bool b = false;
  std::int64_t i = 0;
  std::uint64_t u = 0;
  double d = 0.0;
  if (format::parse_bool(n.value, b)) return b;
  if (format::is_null_word(n.value)) return nullptr;
  if (format::parse_int(n.value, i) == Parsed::ok) return i;
  if (format::parse_int(n.value, u) == Parsed::ok) return u;
  if (format::parse_double(n.value, d) == Parsed::ok) return d;
  return n.value;
}

/// The JSON text of a YAML text (which must parse).
inline std::string yaml_to_json(const std::string& text) {
  const yaml::ParseResult r = yaml::parse(text);
  return r.root ? to_json(*r.root).dump() : "null";
}

}  // namespace ramp::sim::test
