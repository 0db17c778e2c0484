#pragma once
// The scenario format as a tree of maps, derived once from the tables (key.hpp): which keys
// each map has, of what type, with which bounds and defaults. `--set` walks it, the loader
// checks keys against it, and the documentation and the JSON Schema are generated from it.

#include <cstddef>
#include <string>
#include <vector>

#include "sim/scenario/key.hpp"

namespace ramp::sim::format {

/// The type of a key's value.
enum class Type {
  number,           ///< a finite number within Key::bound
  integer,          ///< an integer within Key::bound
  seed,             ///< a non-negative 64-bit integer
  boolean,          ///< true or false
  text,             ///< text, within Key::rule if it has one
  choice,           ///< one of Entry::choices
  numbers,          ///< a list of min_items to max_items numbers within Key::bound
  points,           ///< a list of at least one point [x, y]
  polygon,          ///< a list of 3 to 8 vertices [x, y]
  time_or_forever,  ///< a number > 0 or `forever`
  block,            ///< a map of Entry::block's keys
  one_of,           ///< a map with exactly one of Entry::block's keys
  list,             ///< a list of maps, each of Entry::block's keys (or one of them)
  names,            ///< a map from the scenario's obstacle names to topics
};

struct Block;

/// One key of a map.
struct Entry {
  explicit Entry(const Key& k) : key(k) {}
  Key key;
  Type type{Type::number};
  std::size_t min_items{0};          ///< numbers, points, polygon
  std::size_t max_items{0};          ///< numbers, polygon; list: Key::max_items (0: no limit)
  std::vector<std::string> choices;  ///< choice
  const Block* block{nullptr};       ///< block, one_of; list: its items
  std::string default_yaml;          ///< the field's default as YAML flow text ("": none documented)
  std::string default_json;          ///< the same as JSON ("": none)
};

/// A map of the format: a table's keys, or a one-of's alternatives.
struct Block {
  std::string name;  ///< names it in the JSON Schema's $defs, e.g. "limits"
  std::string what;  ///< how messages name it, e.g. "a map of limits (v, w, a, alpha, min_radius)"
  bool one_of{false};  ///< exactly one of its keys (shapes, script steps)
  std::vector<Entry> entries;

  const Entry* find(const std::string& key) const;
  std::vector<std::string> keys() const;
};

/// The tree of Table<T> (or OneOf<T>), built once: defined in describe.hpp.
template <class T>
const Block& block();

/// The scenario document: block<Scenario>().
const Block& root();

/// "a, b, c"
std::string join(const std::vector<std::string>& keys);

/// "unknown key 'k' in WHERE (did you mean 'key'? allowed: a, b, c)": the message for a key
/// not in `allowed`, suggesting the allowed key within a small edit distance, if any.
std::string unknown_key(const std::string& key, const std::string& where, const std::vector<std::string>& allowed);

}  // namespace ramp::sim::format
