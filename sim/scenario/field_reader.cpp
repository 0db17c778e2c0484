#include "sim/scenario/field_reader.hpp"

#include <algorithm>

#include "sim/scenario/scalar.hpp"
#include "sim/scenario/value_text.hpp"

namespace ramp::sim::format {

using yaml::Mark;
using yaml::Node;

std::string dotted(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string dotted(const std::string& path, std::size_t i) { return dotted(path, std::to_string(i)); }

std::string shown(const std::string& s) {
  std::string t = s.size() > 40 ? s.substr(0, 37) + "..." : s;
  for (auto& c : t)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return "'" + t + "'";
}

std::string describe(const Node& n) {
  switch (n.kind) {
    case Node::Kind::null: return "an empty value";
    case Node::Kind::seq: return "a list";
    case Node::Kind::map: return "a map";
    case Node::Kind::scalar: return (n.quoted ? "the string " : "") + shown(n.value);
  }
  return "?";
}

Checker::Checker(std::string file, std::vector<std::string> overrides, std::string override_file)
    : file_(std::move(file)), overrides_(std::move(overrides)), override_file_(std::move(override_file)) {}

void Checker::error(const Mark& m, const std::string& message) {
  if (errors.size() + 1 >= kMaxErrors) {
    errors.push_back(make(m, "too many errors; stopping after " + std::to_string(errors.size())));
    throw TooManyErrors{};
  }
  errors.push_back(make(m, message));
}

LoadError Checker::make(const Mark& m, std::string message) const {
  LoadError e;
  if (m.source > 0) {
    const std::string& o = overrides_[static_cast<std::size_t>(m.source - 1)];
    e.file = override_file_;
    e.line = m.source;
    e.column = m.column + 1;
    if (message.find("'" + o + "'") == std::string::npos) message += " (in " + override_file_ + " '" + o + "')";
  } else {
    e.file = file_;
    e.line = m.line + 1;
    e.column = m.column + 1;
  }
  e.message = std::move(message);
  return e;
}

Mark Checker::at(const Field& f) {
  if (!f.node) return f.key_mark;
  if (f.node->kind == Node::Kind::null && f.node->mark.source == 0) return f.key_mark;  // `key:` with nothing
  return f.node->mark;
}

Field Checker::get(const Field& map, const std::string& key) {
  Field f;
  f.path = dotted(map.path, key);
  f.key_mark = map.node ? map.node->mark : Mark{};
  if (map.node && map.node->kind == Node::Kind::map) {
    const int i = map.node->index_of(key);
    if (i >= 0) {
      f.node = &map.node->items[static_cast<std::size_t>(i)];
      f.key_mark = map.node->key_marks[static_cast<std::size_t>(i)];
    }
  }
  return f;
}

Field Checker::item(const Field& list, std::size_t i) {
  return Field{&list.node->items[i], list.node->items[i].mark, dotted(list.path, i)};
}

SourceMark Checker::source_mark(const Mark& m) {
  if (m.source != 0) return {};
  return {m.line + 1, m.column + 1};
}

bool Checker::map(const Field& f, const Block& block, const std::string& what, bool empty_ok) {
  if (!f.node || (empty_ok && f.node->kind == Node::Kind::null)) return false;
  if (f.node->kind != Node::Kind::map) {
    error(at(f), name(f) + "expected " + what + ", got " + describe(*f.node));
    return false;
  }
  for (std::size_t i = 0; i < f.node->keys.size(); ++i)
    if (!block.find(f.node->keys[i]))
      error(f.node->key_marks[i],
            unknown_key(f.node->keys[i], f.path.empty() ? "the top level" : f.path, block.keys()));
  return true;
}

bool Checker::required(const Field& f, const std::string& in) {
  if (f.node) return true;
  const std::size_t dot = f.path.rfind('.');
  const std::string key = dot == std::string::npos ? f.path : f.path.substr(dot + 1);
  error(f.key_mark, "missing required key '" + key + "' in " + in);
  return false;
}

bool Checker::number(const Field& f, double& out, const Bound& bound) {
  if (!f.node) return false;
  const Node& n = *f.node;
  if (n.kind != Node::Kind::scalar || n.quoted) {
    error(at(f), name(f) + "expected a number, got " + describe(n));
    return false;
  }
  double v = 0.0;
  switch (parse_double(n.value, v)) {
    case Parsed::ok: break;
    case Parsed::not_number: error(at(f), name(f) + "expected a number, got " + describe(n)); return false;
    case Parsed::non_finite: error(at(f), name(f) + "must be a finite number, got " + describe(n)); return false;
    case Parsed::out_of_range: error(at(f), name(f) + "number out of range: " + describe(n)); return false;
  }
  switch (bound.kind) {
    case Bound::Kind::any: break;
    case Bound::Kind::positive:
      if (!(v > 0.0)) {
        error(at(f), name(f) + "must be > 0, got " + num(v));
        return false;
      }
      break;
    case Bound::Kind::non_negative:
      if (v < 0.0) {
        error(at(f), name(f) + "must be >= 0, got " + num(v));
        return false;
      }
      break;
    case Bound::Kind::closed:
      if (v < bound.lo || v > bound.hi) {
        error(at(f), name(f) + "must be between " + num(bound.lo) + " and " + num(bound.hi) + ", got " + num(v));
        return false;
      }
      break;
  }
  if (bound.least > 0.0 && v < bound.least) {
    error(at(f), name(f) + "must be at least " + num(bound.least) + " m, got " + num(v));
    return false;
  }
  out = v;
  return true;
}

bool Checker::integer_in(const Field& f, int& out, double lo, double hi) {
  if (!f.node) return false;
  const Node& n = *f.node;
  std::int64_t v = 0;
  if (n.kind != Node::Kind::scalar || n.quoted || parse_int(n.value, v) == Parsed::not_number) {
    error(at(f), name(f) + "expected an integer, got " + describe(n));
    return false;
  }
  if (parse_int(n.value, v) != Parsed::ok || static_cast<double>(v) < lo || static_cast<double>(v) > hi) {
    error(at(f), name(f) + "must be an integer between " + num(lo) + " and " + num(hi) + ", got " + describe(n));
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool Checker::unsigned_integer(const Field& f, std::uint64_t& out) {
  if (!f.node) return false;
  const Node& n = *f.node;
  std::uint64_t v = 0;
  const Parsed p = n.kind == Node::Kind::scalar && !n.quoted ? parse_int(n.value, v) : Parsed::not_number;
  if (p == Parsed::ok) {
    out = v;
    return true;
  }
  if (p == Parsed::out_of_range)
    error(at(f), n.value.rfind("-", 0) == 0 ? name(f) + "must be a non-negative integer, got " + describe(n)
                                            : name(f) + "must be at most 18446744073709551615, got " + describe(n));
  else
    error(at(f), name(f) + "expected a non-negative integer, got " + describe(n));
  return false;
}

bool Checker::boolean(const Field& f, bool& out) {
  if (!f.node) return false;
  const Node& n = *f.node;
  if (n.kind != Node::Kind::scalar || n.quoted || !parse_bool(n.value, out)) {
    error(at(f), name(f) + "expected true or false, got " + describe(n));
    return false;
  }
  return true;
}

bool Checker::text(const Field& f, std::string& out) {
  if (!f.node) return false;
  if (f.node->kind != Node::Kind::scalar) {
    error(at(f), name(f) + "expected text, got " + describe(*f.node));
    return false;
  }
  out = f.node->value;
  return true;
}

bool Checker::numbers(const Field& f, std::vector<double>& out, std::size_t min_n, std::size_t max_n,
                      const Bound& bound, const std::string& what) {
  if (!f.node) return false;
  if (f.node->kind != Node::Kind::seq || f.node->items.size() < min_n || f.node->items.size() > max_n) {
    const std::string got =
        f.node->kind == Node::Kind::seq ? std::to_string(f.node->items.size()) + " items" : describe(*f.node);
    error(at(f), name(f) + "expected " + what + ", got " + got);
    return false;
  }
  out.assign(f.node->items.size(), 0.0);
  bool ok = true;
  for (std::size_t i = 0; i < out.size(); ++i) ok = number(item(f, i), out[i], bound) && ok;
  return ok;
}

bool Checker::pair(const Field& f, std::array<double, 2>& out, const Bound& bound, const std::string& what) {
  std::vector<double> v;
  if (!numbers(f, v, 2, 2, bound, what)) return false;
  out = {v[0], v[1]};
  return true;
}

bool Checker::range(const Field& f, std::array<double, 2>& out, const Bound& bound, const std::string& what) {
  std::array<double, 2> r{0, 0};
  if (!pair(f, r, bound, what)) return false;
  if (r[0] > r[1]) {
    error(at(f), name(f) + "min " + num(r[0]) + " is greater than max " + num(r[1]));
    return false;
  }
  out = r;
  return true;
}

}  // namespace ramp::sim::format
