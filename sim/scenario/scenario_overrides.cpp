#include "sim/scenario/scenario_overrides.hpp"

#include <algorithm>

namespace ramp::sim {
namespace {

using format::Block;
using format::Entry;
using format::Type;
using yaml::Node;

/// Where a walk is in the format: what a node there may be.
struct Place {
  enum class Kind { map, names, list, values, value };
  Kind kind{Kind::value};
  const Block* block{nullptr};  ///< map: its keys; list: its items'

  bool is_map() const { return kind == Kind::map || kind == Kind::names; }
  bool is_list() const { return kind == Kind::list || kind == Kind::values; }
  /// The place of an item of a list.
  Place item() const {
    if (kind == Kind::list) return {Kind::map, block};
    return {kind == Kind::values ? Kind::values : Kind::value, nullptr};
  }
  /// The place of `key`'s value in a map (a names map: any key, a topic).
  Place child(const std::string& key) const {
    if (kind == Kind::names || !block) return {};
    const Entry* e = block->find(key);
    if (!e) return {};
    switch (e->type) {
      case Type::block:
      case Type::one_of: return {Kind::map, e->block};
      case Type::list: return {Kind::list, e->block};
      case Type::names: return {Kind::names, nullptr};
      case Type::numbers:
      case Type::points:
      case Type::polygon: return {Kind::values, nullptr};
      default: return {};
    }
  }
};

bool is_index(const std::string& s) {
  return !s.empty() && s.size() <= 9 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string dotted(const std::string& where, const std::string& seg) { return where.empty() ? seg : where + "." + seg; }

std::string trim(const std::string& s, std::size_t& first) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  first = b;
  return s.substr(b, e - b);
}

}  // namespace

std::optional<Override> parse_override(const std::string& text, int index, std::vector<yaml::Problem>& problems) {
  const auto fail = [&](int column, const std::string& msg) {
    problems.push_back({{0, column, index}, "'" + text + "': " + msg});
    return std::nullopt;
  };
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) return fail(0, "expected KEY=VALUE, e.g. planner.population=10");
  Override o;
  o.text = text;
  o.index = index;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = std::min(text.find('.', start), eq);
    std::size_t lead = 0;
    const std::string seg = trim(text.substr(start, dot - start), lead);
    if (seg.empty()) return fail(static_cast<int>(start), "empty key in the path (expected KEY=VALUE, e.g. robot.limits.v=0.5)");
    o.path.push_back(seg);
    o.columns.push_back(static_cast<int>(start + lead));
    if (dot == eq) break;
    start = dot + 1;
  }
  yaml::ParseResult r = yaml::parse(text.substr(eq + 1), yaml::Limits{}, index);
  for (auto& p : r.problems) {
    if (p.mark.line == 0) p.mark.column += static_cast<int>(eq + 1);
    p.message = "'" + text + "': VALUE: " + p.message;
    problems.push_back(p);
  }
  if (!r.problems.empty()) return std::nullopt;
  if (r.root) {
    o.value = std::move(*r.root);
    yaml::relocate(o.value, index, static_cast<int>(eq + 1));
  } else {  // "KEY=": an empty value
    o.value.mark = {0, static_cast<int>(eq + 1), index};
  }
  return o;
}

namespace {

/// Walk the override's path; with `apply` false only check it, with `apply` true create what is
/// absent and put the value in.
bool walk(Node& root, const Override& o, bool apply, std::vector<yaml::Problem>& problems, const Block& block,
          const std::string& root_name) {
  Node scratch;  // stands for absent levels while checking
  Node* cur = &root;
  Place ctx{Place::Kind::map, &block};
  std::string where;  // dotted path of `cur`
  for (std::size_t k = 0; k < o.path.size(); ++k) {
    const std::string& seg = o.path[k];
    const bool last = k + 1 == o.path.size();
    // Report at this segment, or at the next one when it is the part that cannot exist.
    const auto fail = [&](const std::string& msg, std::size_t at = 0) {
      problems.push_back({{0, o.columns[k + at], o.index}, "'" + o.text + "': " + msg});
      return false;
    };
    const std::string here = where.empty() ? root_name : where;
    Node* next = nullptr;
    if (cur->kind == Node::Kind::seq || (cur->kind == Node::Kind::null && ctx.is_list())) {
      const std::size_t n = cur->items.size();
      if (!is_index(seg)) return fail(here + " is a list: expected an index from 0, got '" + seg + "'");
      const std::size_t i = std::stoul(seg);
      if (i >= n)
        return fail("index " + seg + " is out of range: " + here + " has " + std::to_string(n) +
                    (n == 1 ? " entry" : " entries"));
      next = &cur->items[i];
      ctx = ctx.item();
    } else if (ctx.is_map() && (cur->kind == Node::Kind::map || cur->kind == Node::Kind::null)) {
      if (ctx.kind == Place::Kind::map && !ctx.block->find(seg))
        return fail(format::unknown_key(seg, here, ctx.block->keys()));
      const Place cctx = ctx.child(seg);
      next = cur->find(seg);
      if (!next && !last && !cctx.is_map())
        return fail(dotted(where, seg) + (cctx.is_list() ? " is not in the file: index " + o.path[k + 1] +
                                                                       " is out of range"
                                                                 : " is a value: it has no part '" + o.path[k + 1] + "'"),
                    1);
      if (!next && !apply) {
        scratch = Node{};
        next = &scratch;
      } else if (!next) {  // create the key; an absent or empty map becomes a map
        cur->kind = Node::Kind::map;
        cur->keys.push_back(seg);
        cur->key_marks.push_back({0, o.columns[k], o.index});
        cur->items.emplace_back();
        cur->items.back().mark = {0, o.columns[k], o.index};
        next = &cur->items.back();
      }
      ctx = cctx;
    } else if (cur->kind == Node::Kind::map) {
      return fail(here + " takes no keys: it has no part '" + seg + "'");
    } else {
      return fail(here + " is " + (cur->kind == Node::Kind::null ? "empty" : "a value") + ": it has no part '" + seg +
                  "'");
    }
    where = dotted(where, seg);
    cur = next;
  }
  if (apply) *cur = o.value;
  return true;
}

}  // namespace

std::vector<Override> parse_overrides(const std::vector<std::string>& texts, std::vector<yaml::Problem>& problems) {
  std::vector<Override> out;
  for (std::size_t i = 0; i < texts.size(); ++i)
    if (auto o = parse_override(texts[i], static_cast<int>(i + 1), problems)) out.push_back(std::move(*o));
  return out;
}

bool apply_override(Node& root, const Override& o, std::vector<yaml::Problem>& problems, const Block& block,
                    const std::string& root_name) {
  if (!walk(root, o, false, problems, block, root_name)) return false;
  return walk(root, o, true, problems, block, root_name);
}

}  // namespace ramp::sim
