#pragma once
// Building the format tree (format_tree.hpp) from the tables: block<T>() describes Table<T>
// or OneOf<T> once, from a default-constructed sample, so defaults are the structs' own.

#include <type_traits>
#include <vector>

#include "sim/scenario/format_tree.hpp"
#include "sim/scenario/render.hpp"
#include "sim/scenario/sections/top_level.hpp"

namespace ramp::sim::format {
namespace detail {

template <class T>
struct is_choice : std::false_type {};
template <class E>
struct is_choice<Choice<E>> : std::true_type {};

/// A list of maps: std::vector of a table's or a one-of's type.
template <class T>
struct list_item {
  using type = void;
};
template <class T>
struct list_item<std::vector<T>> {
  using type = std::conditional_t<has_table<T>::value || has_one_of<T>::value, T, void>;
};
template <class T>
constexpr bool is_list_of_maps = !std::is_void_v<typename list_item<T>::type>;

/// A default-constructed value to describe; a view gets a default-constructed target.
template <class T, class = void>
struct Sample {
  T value;
};
template <class T>
struct Sample<T, std::void_t<typename T::Target>> {
  typename T::Target target;
  T value{target};
};

/// The type, bounds and default of a leaf (a value that is not a map or a list of maps).
void describe_leaf(Entry& e, double v);
void describe_leaf(Entry& e, int v);
void describe_leaf(Entry& e, std::uint64_t v);
void describe_leaf(Entry& e, bool v);
void describe_leaf(Entry& e, const std::string& v);
void describe_leaf(Entry& e, const std::array<double, 2>& v);
void describe_leaf(Entry& e, const Pose& v);
void describe_leaf(Entry& e, const Goal& v);
void describe_leaf(Entry& e, const TimeOrForever& v);
void describe_leaf(Entry& e, const std::vector<Vec2>& v);
void describe_leaf(Entry& e, const Polygon& v);
void describe_leaf(Entry& e, const ObstacleTopics& v);

/// Drop the default of a key that has none (required keys, alternatives).
void no_default(Entry& e);

template <class T>
Block build();

/// Adds an Entry per key (or alternative) it is called with.
struct Describer {
  Block& out;

  template <class T>
  void operator()(const Key& k, T&& field) {
    using V = std::decay_t<T>;
    Entry e{k};
    if constexpr (has_table<V>::value) {
      e.type = Type::block;
      e.block = &block<V>();
    } else if constexpr (has_one_of<V>::value) {
      e.type = Type::one_of;
      e.block = &block<V>();
      e.default_yaml = render(field, Style::yaml);
      e.default_json = render(field, Style::json);
    } else if constexpr (is_choice<V>::value) {
      e.type = Type::choice;
      for (const auto& n : field.names) e.choices.emplace_back(n.first);
      e.default_yaml = render(field, Style::yaml);
      e.default_json = render(field, Style::json);
    } else if constexpr (is_list_of_maps<V>) {
      e.type = Type::list;
      e.block = &block<typename list_item<V>::type>();
      e.max_items = k.max_items;
      e.default_yaml = e.default_json = "[]";
    } else {
      describe_leaf(e, field);
    }
    if (k.is_required) no_default(e);
    out.entries.push_back(std::move(e));
  }

  /// An alternative of a one-of: described as a key, without a default.
  template <class Kind, class T>
  void operator()(const Key& k, Kind, T&& field) {
    (*this)(k, std::forward<T>(field));
    no_default(out.entries.back());
  }
};

template <class T>
Block build() {
  Sample<T> sample;
  Block b;
  Describer d{b};
  if constexpr (has_table<T>::value) {
    b.name = Table<T>::name;
    if (Table<T>::what) b.what = Table<T>::what;
    Table<T>::keys(sample.value, d);
  } else {
    b.name = OneOf<T>::name;
    b.what = OneOf<T>::what;
    b.one_of = true;
    OneOf<T>::alternatives(sample.value, d);
  }
  if (b.what.empty()) b.what = "a map of " + join(b.keys());
  return b;
}

}  // namespace detail

template <class T>
const Block& block() {
  static const Block b = detail::build<T>();
  return b;
}

}  // namespace ramp::sim::format
