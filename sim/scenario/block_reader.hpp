#pragma once
// Reading a map of the format by its table: the table calls the reader with each key in
// order, and the reader reads the value by the key's type (field_reader.hpp), nested maps by
// their own tables. A section adds what needs more than one key's value through hooks: a key
// it reads itself, a check after a key.

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sim/scenario/describe.hpp"
#include "sim/scenario/field_reader.hpp"
#include "sim/scenario/sections/shape.hpp"

namespace ramp::sim::format {

/// Checks a point of a list of points (goto) besides its form; reports and returns false if bad.
using PointCheck = std::function<bool(const Field&, const Vec2&)>;

// One value by its type; absent (f.node == nullptr) is not handled here. False after an error.
bool read_value(Checker& c, const Key& k, const Field& f, double& out);
bool read_value(Checker& c, const Key& k, const Field& f, int& out);
bool read_value(Checker& c, const Key& k, const Field& f, std::uint64_t& out);
bool read_value(Checker& c, const Key& k, const Field& f, bool& out);
bool read_value(Checker& c, const Key& k, const Field& f, std::string& out);
bool read_value(Checker& c, const Key& k, const Field& f, std::array<double, 2>& out);
bool read_value(Checker& c, const Key& k, const Field& f, Pose& out);
bool read_value(Checker& c, const Key& k, const Field& f, Goal out);
bool read_value(Checker& c, const Key& k, const Field& f, TimeOrForever out);
bool read_value(Checker& c, const Key& k, const Field& f, Polygon out);
bool read_value(Checker& c, const Key& k, const Field& f, Shape& out);
/// A list of at least one point [x, y], each also checked by `check` if given.
bool read_points(Checker& c, const Field& f, std::vector<Vec2>& out, const PointCheck& check);

template <class E>
bool read_value(Checker& c, const Key& k, const Field& f, Choice<E> out) {
  std::string t;
  if (!c.text(f, t)) return false;
  std::vector<std::string> names;
  for (const auto& [name, value] : out.names) {
    if (t == name) {
      out.value = value;
      return true;
    }
    names.emplace_back(name);
  }
  c.error(Checker::at(f), f.path + ": unknown " + k.noun + " " + shown(t) + " (one of " + join(names) + ")");
  return false;
}

template <class T>
bool read_block(Checker& c, const Field& f, T&& out, bool empty_ok, bool required_first = false,
                const PointCheck& point_check = {});

/// Reads the keys of one map as its table calls it.
class BlockReader {
 public:
  using Read = std::function<bool(const Field&)>;
  using Check = std::function<void(const Field&, bool ok)>;

  BlockReader(Checker& c, Field map) : c_(c), map_(std::move(map)) {}

  /// `key` is read by `read`, also when absent (unless it is required), not by its type.
  BlockReader& custom(const char* key, Read read) {
    custom_.emplace_back(key, std::move(read));
    return *this;
  }
  /// `check` runs after `key` is read, when present, with whether it was read well.
  BlockReader& after(const char* key, Check check) {
    after_.emplace_back(key, std::move(check));
    return *this;
  }
  /// Missing required keys were reported before (script steps report them before any value).
  BlockReader& required_reported() {
    required_reported_ = true;
    return *this;
  }
  /// Lists of points are checked with this too.
  PointCheck point_check;

  /// Whether `key` was absent (and optional) or read well.
  bool ok(const char* key) const {
    for (const auto& [k, good] : results_)
      if (k == key) return good;
    return true;
  }
  bool all_ok() const {
    for (const auto& r : results_)
      if (!r.second) return false;
    return true;
  }
  const Field& map() const { return map_; }

  template <class T>
  void operator()(const Key& k, T&& field) {
    const Field f = Checker::get(map_, k.name);
    bool good = true;
    if (!f.node && k.is_required) {
      if (!required_reported_) c_.required(f, where());
      good = false;
    } else if (const Read* read = find(custom_, k.name)) good = (*read)(f);
    else if (f.node) good = read_typed(k, f, std::forward<T>(field));
    results_.emplace_back(k.name, good);
    if (f.node)
      if (const Check* check = find(after_, k.name)) (*check)(f, good);
  }

 private:
  template <class T>
  bool read_typed(const Key& k, const Field& f, T&& field) {
    using V = std::decay_t<T>;
    if constexpr (has_table<V>::value) {
      return read_block(c_, f, field, !k.is_required);
    } else if constexpr (std::is_same_v<V, std::vector<Vec2>>) {
      return read_points(c_, f, field, point_check);
    } else if constexpr (detail::is_list_of_maps<V> || std::is_same_v<V, ObstacleTopics>) {
      c_.error(Checker::at(f), f.path + ": internal error: no reader for this key");  // sections read these
      return false;
    } else {
      return read_value(c_, k, f, std::forward<T>(field));
    }
  }

  std::string where() const { return map_.path.empty() ? "the top level" : map_.path; }

  template <class H>
  static const H* find(const std::vector<std::pair<const char*, H>>& hooks, const char* key) {
    for (const auto& [k, h] : hooks)
      if (std::string(k) == key) return &h;
    return nullptr;
  }

  Checker& c_;
  Field map_;
  std::vector<std::pair<const char*, Read>> custom_;
  std::vector<std::pair<const char*, Check>> after_;
  std::vector<std::pair<const char*, bool>> results_;
  bool required_reported_{false};
};

/// A map with the keys of Table<T>: unknown keys reported first, then every key in order.
/// False if it is not a map (an error, unless `empty_ok` and empty) or a key was bad. With
/// `required_first`, every missing required key is reported before any value is read; lists of
/// points are checked with `point_check` too.
template <class T>
bool read_block(Checker& c, const Field& f, T&& out, bool empty_ok, bool required_first,
                const PointCheck& point_check) {
  using V = std::decay_t<T>;
  const Block& b = block<V>();
  if (!c.map(f, b, b.what, empty_ok)) return !f.node || (empty_ok && f.node->kind == yaml::Node::Kind::null);
  bool ok = true;
  if (required_first)
    for (const Entry& e : b.entries)
      if (e.key.is_required) ok = c.required(Checker::get(f, e.key.name), f.path) && ok;
  BlockReader r(c, f);
  if (required_first) r.required_reported();
  r.point_check = point_check;
  Table<V>::keys(out, r);
  return r.all_ok() && ok;
}

}  // namespace ramp::sim::format
