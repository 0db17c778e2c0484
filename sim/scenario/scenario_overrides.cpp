#include "sim/scenario/scenario_overrides.hpp"

#include <algorithm>

#include "sim/scenario/scenario_schema.hpp"

namespace ramp::sim {
namespace {

using schema::Ctx;
using yaml::Node;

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
bool walk(Node& root, const Override& o, bool apply, std::vector<yaml::Problem>& problems) {
  Node scratch;  // stands for absent levels while checking
  Node* cur = &root;
  Ctx ctx = Ctx::root;
  std::string where;  // dotted path of `cur`
  for (std::size_t k = 0; k < o.path.size(); ++k) {
    const std::string& seg = o.path[k];
    const bool last = k + 1 == o.path.size();
    // Report at this segment, or at the next one when it is the part that cannot exist.
    const auto fail = [&](const std::string& msg, std::size_t at = 0) {
      problems.push_back({{0, o.columns[k + at], o.index}, "'" + o.text + "': " + msg});
      return false;
    };
    const std::string here = where.empty() ? "the top level" : where;
    Node* next = nullptr;
    if (cur->kind == Node::Kind::seq || (cur->kind == Node::Kind::null && schema::is_list(ctx))) {
      const std::size_t n = cur->items.size();
      if (!is_index(seg)) return fail(here + " is a list: expected an index from 0, got '" + seg + "'");
      const std::size_t i = std::stoul(seg);
      if (i >= n)
        return fail("index " + seg + " is out of range: " + here + " has " + std::to_string(n) +
                    (n == 1 ? " entry" : " entries"));
      next = &cur->items[i];
      ctx = schema::item(ctx);
    } else if (schema::is_map(ctx) && (cur->kind == Node::Kind::map || cur->kind == Node::Kind::null)) {
      const auto& allowed = schema::keys(ctx);
      if (!schema::open_map(ctx) && std::find(allowed.begin(), allowed.end(), seg) == allowed.end())
        return fail(schema::unknown_key(seg, here, allowed));
      const Ctx cctx = schema::child(ctx, seg);
      next = cur->find(seg);
      if (!next && !last && !schema::is_map(cctx))
        return fail(dotted(where, seg) + (schema::is_list(cctx) ? " is not in the file: index " + o.path[k + 1] +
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

bool apply_override(Node& root, const Override& o, std::vector<yaml::Problem>& problems) {
  if (!walk(root, o, false, problems)) return false;
  return walk(root, o, true, problems);
}

}  // namespace ramp::sim
