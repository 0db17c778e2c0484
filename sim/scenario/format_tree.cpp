#include "sim/scenario/format_tree.hpp"

#include <algorithm>

#include "sim/scenario/describe.hpp"

namespace ramp::sim::format {

const Entry* Block::find(const std::string& key) const {
  for (const Entry& e : entries)
    if (key == e.key.name) return &e;
  return nullptr;
}

std::vector<std::string> Block::keys() const {
  std::vector<std::string> k;
  for (const Entry& e : entries) k.emplace_back(e.key.name);
  return k;
}

const Block& root() { return block<Scenario>(); }

std::string join(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

namespace {

/// Levenshtein distance of two short strings.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string unknown_key(const std::string& key, const std::string& where, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_d = 0;
  if (key.size() <= 64) {  // long keys are not typos, and not worth the time
    const std::size_t limit = std::max<std::size_t>(1, key.size() / 3);
    for (const auto& k : allowed) {
      const std::size_t d = distance(key, k);
      if (d <= limit && (best.empty() || d < best_d)) best = k, best_d = d;
    }
  }
  return "unknown key '" + key + "' in " + where + " (" + (best.empty() ? "" : "did you mean '" + best + "'? ") +
         "allowed: " + join(allowed) + ")";
}

namespace detail {
namespace {

void set_default(Entry& e, const std::string& yaml, const std::string& json) {
  e.default_yaml = yaml;
  e.default_json = json;
}

template <class T>
void rendered(Entry& e, const T& v) {
  set_default(e, render(v, Style::yaml), render(v, Style::json));
}

}  // namespace

void describe_leaf(Entry& e, double v) {
  e.type = Type::number;
  rendered(e, v);
}
void describe_leaf(Entry& e, int v) {
  e.type = Type::integer;
  rendered(e, v);
}
void describe_leaf(Entry& e, std::uint64_t v) {
  e.type = Type::seed;
  rendered(e, v);
}
void describe_leaf(Entry& e, bool v) {
  e.type = Type::boolean;
  rendered(e, v);
}
void describe_leaf(Entry& e, const std::string& v) {
  e.type = Type::text;
  set_default(e, v.empty() ? "\"\"" : render(v, Style::yaml), render(v, Style::json));
}
void describe_leaf(Entry& e, const std::array<double, 2>& v) {
  e.type = Type::numbers;
  e.min_items = e.max_items = 2;
  rendered(e, v);
}
void describe_leaf(Entry& e, const Pose& v) {
  e.type = Type::numbers;
  e.min_items = e.max_items = 3;
  rendered(e, v);
}
void describe_leaf(Entry& e, const Goal& v) {
  e.type = Type::numbers;
  e.min_items = 2;
  e.max_items = 3;
  rendered(e, v);
}
void describe_leaf(Entry& e, const TimeOrForever&) { e.type = Type::time_or_forever; }
void describe_leaf(Entry& e, const std::vector<Vec2>& v) {
  e.type = Type::points;
  e.min_items = 1;
  rendered(e, v);
}
void describe_leaf(Entry& e, const Polygon&) {
  e.type = Type::polygon;
  e.min_items = 3;
  e.max_items = 8;
}
void describe_leaf(Entry& e, const ObstacleTopics&) { e.type = Type::names; }

void no_default(Entry& e) { set_default(e, "", ""); }

}  // namespace detail
}  // namespace ramp::sim::format
