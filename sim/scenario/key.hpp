#pragma once
// The vocabulary of the format's tables. Each key of the scenario format is one Key, written
// once in its section's table (sections/*.hpp): its name, unit, meaning, bounds and default.
// The loader, the documentation, `--set`, the JSON Schema and the YAML writer all read it.
//
// A table is a Table<T> specialisation with `keys(T&, f)` calling f(Key, field) for each key
// in the order of the documentation; the C++ type of `field` (or of a view below) is the
// key's type. A choice of one key among several (shapes, script steps) is a OneOf<T> with
// `alternatives(T&, f)` calling f(Key, kind, field).

#include <cstddef>
#include <type_traits>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "planner/types.hpp"

namespace ramp::sim::format {

/// What a number must be; lists apply it to each of their numbers.
struct Bound {
  enum class Kind { any, positive, non_negative, closed };
  Kind kind{Kind::any};
  double lo{0.0};     ///< closed: smallest allowed value
  double hi{0.0};     ///< closed: largest allowed value (may be +inf)
  double least{0.0};  ///< > 0: positive values below it are refused as well ("must be at least")
};

/// What a text must be: a whole-value pattern (ECMAScript), a length, a word it must not be.
struct TextRule {
  TextRule(const char* pattern, std::size_t max_length, const char* message, const char* doc,
           const char* forbidden = nullptr)
      : pattern(pattern), max_length(max_length), message(message), doc(doc), forbidden(forbidden),
        re(pattern, std::regex::ECMAScript | std::regex::optimize) {}
  const char* pattern;
  std::size_t max_length;  ///< [characters]
  const char* message;     ///< what an error says after the value, e.g. "must match [a-z0-9_-]+ ..."
  const char* doc;         ///< the documentation's "allowed" column
  const char* forbidden;   ///< a value the pattern allows but the format does not, or nullptr

  bool allows(const std::string& s) const {
    return s.size() <= max_length && (!forbidden || s != forbidden) && std::regex_match(s, re);
  }

 private:
  std::regex re;
};

/// One key of a table. The setters return the key, so a table row reads as one expression:
/// `f(Key("v", "m/s", "max linear speed").positive(), limits.v)`.
struct Key {
  Key(const char* name, const char* unit, const char* doc) : name(name), unit(unit), doc(doc) {}

  const char* name;
  const char* unit;  ///< e.g. "m", "m/s"; "" for counts, flags and text
  const char* doc;   ///< meaning, one line
  Bound bound;
  bool is_required{false};
  bool is_range{false};            ///< a pair [min, max] with min <= max
  const char* form{nullptr};       ///< how messages name the expected value, e.g. "a pose [x, y, theta]"
  const char* type_name{nullptr};  ///< the documentation's type column, when not the type's own
  const char* shown_default{nullptr};  ///< the default as documented, when it is not the field's value
  const char* noun{nullptr};       ///< choices: "unknown NOUN 'x' (one of ...)"
  const TextRule* rule{nullptr};   ///< text: what it must be
  std::size_t max_items{0};        ///< lists of maps: at most this many (0: no limit)
  bool inline_docs{false};         ///< a nested map documented as rows NAME.KEY of its parent's table

  Key& required() {
    is_required = true;
    return *this;
  }
  Key& positive() {
    bound.kind = Bound::Kind::positive;
    return *this;
  }
  Key& non_negative() {
    bound.kind = Bound::Kind::non_negative;
    return *this;
  }
  Key& between(double lo, double hi) {
    bound.kind = Bound::Kind::closed;
    bound.lo = lo;
    bound.hi = hi;
    return *this;
  }
  Key& at_least(double least) {
    bound.least = least;
    return *this;
  }
  Key& range() {
    is_range = true;
    return *this;
  }
  Key& as(const char* what) {
    form = what;
    return *this;
  }
  Key& type(const char* t) {
    type_name = t;
    return *this;
  }
  Key& shows(const char* default_text) {
    shown_default = default_text;
    return *this;
  }
  Key& called(const char* n) {
    noun = n;
    return *this;
  }
  Key& must(const TextRule& r) {
    rule = &r;
    return *this;
  }
  Key& at_most(std::size_t n) {
    max_items = n;
    return *this;
  }
  Key& documented_inline() {
    inline_docs = true;
    return *this;
  }
};

/// The table of a map's keys: specialised per struct (or view) with
///   static constexpr const char* name;  // names the map in the JSON Schema's $defs
///   static constexpr const char* what;  // "a map of ...", how messages name it (nullptr: its keys)
///   template <class F> static void keys(T& t, F&& f);
template <class T>
struct Table {};

/// A map with exactly one key out of several, each an alternative: specialised with
///   static constexpr const char* name;
///   template <class F> static void alternatives(T& t, F&& f);  // f(Key, kind, field)
template <class T>
struct OneOf {};

template <class T, class = void>
struct has_table : std::false_type {};
template <class T>
struct has_table<T, std::void_t<decltype(Table<T>::name)>> : std::true_type {};

template <class T, class = void>
struct has_one_of : std::false_type {};
template <class T>
struct has_one_of<T, std::void_t<decltype(OneOf<T>::name)>> : std::true_type {};

// ---- views: fields whose YAML form is not their C++ type's ----

/// Names for the values of an enum, in the order of the documentation.
template <class E>
using Names = std::vector<std::pair<const char*, E>>;

/// An enum written as one of its names.
template <class E>
struct Choice {
  E& value;
  const Names<E>& names;
};

/// A goal: a position [x, y], or a pose [x, y, theta] whose theta is a soft preference.
struct Goal {
  Vec2& position;
  bool& has_theta;
  double& theta;
};

/// A time in seconds, or `forever` (+inf).
struct TimeOrForever {
  double& time;
};

/// A convex polygon, counter-clockwise, 3 to 8 vertices.
struct Polygon {
  std::vector<Vec2>& vertices;
};

/// A map from obstacle names to topics, one entry per obstacle in their order ("" for none);
/// the names come from the scenario, so the section reads it itself.
struct ObstacleTopics {
  std::vector<std::string>& topics;
};

}  // namespace ramp::sim::format
