#include "sim/scenario/scenario_writer.hpp"

#include <any>
#include <optional>
#include <sstream>

#include "sim/scenario/describe.hpp"

namespace ramp::sim {
namespace {

using namespace format;

using Entries = std::vector<std::pair<std::string, std::string>>;

/// A field the tables gave, kept to compare with its counterpart: a pointer to a struct's
/// field, or a copy of a view (which refers to the struct's fields itself).
template <class F>
std::any hold(F&& field) {
  if constexpr (std::is_lvalue_reference_v<F>) return &field;
  else return std::decay_t<F>(field);
}
template <class F>
std::decay_t<F>& unhold(std::any& a) {
  if constexpr (std::is_lvalue_reference_v<F>) return *std::any_cast<std::decay_t<F>*>(a);
  else return std::any_cast<std::decay_t<F>&>(a);
}

class Writer {
 public:
  explicit Writer(const Scenario& whole) : whole_(whole) {}

  /// The keys of a map to write: required ones, and those that differ from `ref`.
  template <class T>
  Entries entries(T&& v, T&& ref) {
    using V = std::decay_t<T>;
    std::vector<std::any> refs;
    Table<V>::keys(ref, [&](const Key&, auto&& f) { refs.push_back(hold(std::forward<decltype(f)>(f))); });
    Entries out;
    std::size_t i = 0;
    Table<V>::keys(v, [&](const Key& k, auto&& f) {
      auto& r = unhold<decltype(f)>(refs[i++]);
      if (auto text = diff(k, f, r)) out.emplace_back(k.name, *text);
    });
    return out;
  }

  /// Each obstacle as a flow map, its shape and limits compared with the robot's.
  std::vector<std::string> obstacles(std::vector<ObstacleSpec>& list) {
    std::vector<std::string> items;
    for (ObstacleSpec& o : list) {
      ObstacleSpec ref;
      ref.shape = whole_.robot.shape;
      ref.limits = whole_.robot.limits;
      items.push_back(flow_map(entries(o, ref), Style::yaml));
    }
    return items;
  }

 private:
  /// The text to write for key `k`'s value `v` against its default `ref`; nullopt: leave it out.
  template <class V>
  std::optional<std::string> diff(const Key& k, V& v, V& ref) {
    std::string text;
    if constexpr (has_table<V>::value) {
      const Entries e = entries(v, ref);
      if (e.empty() && !k.is_required) return std::nullopt;
      return flow_map(e, Style::yaml);
    } else if constexpr (std::is_same_v<V, std::vector<ObstacleSpec>>) {
      text = flow_list(obstacles(v));
    } else if constexpr (std::is_same_v<V, std::vector<ScriptStep>>) {
      std::vector<std::string> steps;
      for (ScriptStep& st : v) steps.push_back(render(st, Style::yaml));
      text = flow_list(steps);
    } else if constexpr (std::is_same_v<V, ObstacleTopics>) {
      Entries e;
      for (std::size_t i = 0; i < whole_.obstacles.size() && i < v.topics.size(); ++i)
        if (!v.topics[i].empty() && v.topics[i] != default_obstacle_topic(whole_.obstacles[i].name))
          e.emplace_back(key_text(whole_.obstacles[i].name, Style::yaml), text_value(v.topics[i], Style::yaml));
      if (e.empty()) return std::nullopt;
      return flow_map(e, Style::yaml);
    } else {
      text = render(v, Style::yaml);
      if (!k.is_required && text == render(ref, Style::yaml)) return std::nullopt;
      return text;
    }
    if (!k.is_required && text == "[]") return std::nullopt;
    return text;
  }

  const Scenario& whole_;
};

}  // namespace

std::string scenario_yaml(const Scenario& s, const std::string& comment) {
  Scenario v = s, ref;
  Writer w(v);
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "#" << (line.empty() ? "" : " ") << line << "\n";
  for (const auto& [key, text] : w.entries(v, ref)) {
    if (key != "obstacles") {
      out << key << ": " << text << "\n";
      continue;
    }
    out << "obstacles:\n";
    for (const std::string& item : w.obstacles(v.obstacles)) out << "  - " << item << "\n";
  }
  return out.str();
}

}  // namespace ramp::sim
