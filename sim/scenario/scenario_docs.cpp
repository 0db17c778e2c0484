#include "sim/scenario/scenario_docs.hpp"

#include <cmath>

#include "sim/scenario/describe.hpp"
#include "sim/scenario/format_tree.hpp"
#include "sim/scenario/generators/registry.hpp"

namespace ramp::sim {
namespace {

using format::Block;
using format::Bound;
using format::Entry;
using format::num;
using format::Type;

std::string code(const std::string& s) { return "`" + s + "`"; }

std::string bound_text(const Bound& b) {
  if (b.least > 0.0) return ">= " + num(b.least);
  switch (b.kind) {
    case Bound::Kind::any: return "any";
    case Bound::Kind::positive: return "> 0";
    case Bound::Kind::non_negative: return ">= 0";
    case Bound::Kind::closed: return std::isinf(b.hi) ? ">= " + num(b.lo) : num(b.lo) + " to " + num(b.hi);
  }
  return "";
}

std::string type_text(const Entry& e) {
  if (e.key.type_name) return e.key.type_name;
  switch (e.type) {
    case Type::number: return "number";
    case Type::integer:
    case Type::seed: return "integer";
    case Type::boolean: return "bool";
    case Type::text:
    case Type::choice: return "text";
    case Type::numbers: return e.max_items == 3 && e.min_items == 3 ? "pose" : "list";
    case Type::points:
    case Type::polygon: return "`[[x, y], ...]`";
    case Type::time_or_forever: return "number or `forever`";
    case Type::block:
    case Type::names: return "map";
    case Type::one_of: return e.block->name;
    case Type::list: return "list";
  }
  return "";
}

std::string allowed_text(const Entry& e) {
  switch (e.type) {
    case Type::number: return bound_text(e.key.bound);
    case Type::integer: return num(e.key.bound.lo) + " to " + num(e.key.bound.hi);
    case Type::seed: return "0 to 18446744073709551615";
    case Type::boolean: return "`true`, `false`";
    case Type::text: return e.key.rule ? e.key.rule->doc : "any";
    case Type::choice: {
      std::string s;
      for (const auto& c : e.choices) s += (s.empty() ? "" : ", ") + code(c);
      return s;
    }
    case Type::numbers: {
      const std::string each = e.key.bound.kind == Bound::Kind::any && e.key.bound.least <= 0.0
                                   ? std::string()
                                   : "each " + bound_text(e.key.bound);
      if (e.key.is_range) return "min <= max" + (each.empty() ? "" : ", " + each);
      return each.empty() ? "any" : each;
    }
    case Type::points: return "at least one point";
    case Type::polygon: return "3 to 8 vertices";
    case Type::time_or_forever: return "> 0, or `forever`";
    case Type::list: return e.max_items ? "at most " + std::to_string(e.max_items) : "";
    case Type::names: return e.key.rule ? e.key.rule->doc + std::string(" each") : "";
    case Type::block:
    case Type::one_of: return "";
  }
  return "";
}

std::string default_text(const Entry& e) {
  if (e.key.shown_default) return e.key.shown_default;
  if (e.key.is_required) return "required";
  if (e.type == Type::block) return "defaults";
  return e.default_yaml.empty() ? "" : code(e.default_yaml);
}

/// One row per key; the keys of a nested map documented inline, or of an alternative of a
/// one-of that is a map, follow as rows PREFIX.KEY.
void rows(const Block& b, const std::string& prefix, std::string& md) {
  for (const Entry& e : b.entries) {
    const std::string key = prefix + e.key.name;
    md += "| " + code(key) + " | " + type_text(e) + " | " + e.key.unit + " | " + default_text(e) + " | " +
          allowed_text(e) + " | " + e.key.doc + " |\n";
    if (e.type == Type::block && (e.key.inline_docs || b.one_of)) rows(*e.block, key + ".", md);
  }
}

}  // namespace

std::string format_table_markdown(const Block& b) {
  std::string md = "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  rows(b, "", md);
  return md;
}

namespace {

std::string table(const Block& b) { return format_table_markdown(b); }

const Block& section(const char* key) { return *format::root().find(key)->block; }

}  // namespace

std::vector<DocSection> doc_sections() {
  const Block& root = format::root();
  const Block& obstacle = section("obstacles");
  return {
      {"top-level", table(root)},
      {"world", table(section("world"))},
      {"shapes", table(format::block<Shape>())},
      {"robot", table(section("robot"))},
      {"obstacles", table(obstacle)},
      {"steps", table(*obstacle.find("script")->block)},
      {"planner-params", planner_params_markdown()},
      {"sim", table(section("sim"))},
      {"hostile", table(section("hostile"))},
      {"bridge", table(section("bridge"))},
      {"generators", gen::families_markdown()},
  };
}

std::string planner_params_markdown() { return table(section("planner")); }

std::string doc_begin(const std::string& name) {
  return "<!-- " + name + ":begin (generated from the format's tables; do not edit) -->\n";
}
std::string doc_end(const std::string& name) { return "<!-- " + name + ":end -->"; }

std::string regenerate_readme(const std::string& readme, std::vector<std::string>& missing) {
  std::string out = readme;
  for (const DocSection& s : doc_sections()) {
    const std::string begin = doc_begin(s.name), end = doc_end(s.name);
    const std::size_t b = out.find(begin), e = out.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b) {
      missing.push_back(s.name);
      continue;
    }
    out.replace(b + begin.size(), e - b - begin.size(), s.markdown);
  }
  return out;
}

}  // namespace ramp::sim
