#pragma once
// A value of the format as flow text, YAML (`{octagon: 0.2}`) or JSON (`{"octagon": 0.2}`):
// what the YAML writer emits and what the documentation and the JSON Schema give as defaults.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/scenario/key.hpp"
#include "sim/scenario/value_text.hpp"

namespace ramp::sim::format {

std::string render(double v, Style s);
std::string render(int v, Style s);
std::string render(std::uint64_t v, Style s);
std::string render(bool v, Style s);
std::string render(const std::string& v, Style s);
std::string render(const std::array<double, 2>& v, Style s);
std::string render(const Pose& v, Style s);
std::string render(const Goal& v, Style s);
std::string render(const TimeOrForever& v, Style s);
std::string render(const std::vector<Vec2>& points, Style s);
std::string render(const Polygon& v, Style s);

/// A map key: plain in YAML, quoted in JSON.
std::string key_text(const std::string& key, Style s);
/// "{k: v, ...}" / "[a, b, ...]" of texts already rendered.
std::string flow_map(const std::vector<std::pair<std::string, std::string>>& entries, Style s);
std::string flow_list(const std::vector<std::string>& items);

template <class E>
std::string render(const Choice<E>& c, Style s) {
  for (const auto& [name, value] : c.names)
    if (value == c.value) return text_value(name, s);
  return "";
}

/// A map of a table's keys, every one: `{speed: 0.3, time: 2}`.
template <class T>
std::enable_if_t<has_table<T>::value, std::string> render(T& v, Style s) {
  std::vector<std::pair<std::string, std::string>> entries;
  Table<T>::keys(v, [&](const Key& k, auto&& field) { entries.emplace_back(key_text(k.name, s), render(field, s)); });
  return flow_map(entries, s);
}

/// A one-of (shape, step) as `{key: value}` of its alternative of the value's kind.
template <class T>
std::enable_if_t<has_one_of<T>::value, std::string> render(T& v, Style s) {
  std::string out;
  OneOf<T>::alternatives(v, [&](const Key& k, auto kind, auto&& field) {
    if (kind == v.kind) out = flow_map({{key_text(k.name, s), render(field, s)}}, s);
  });
  return out;
}

}  // namespace ramp::sim::format
