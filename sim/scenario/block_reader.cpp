#include "sim/scenario/block_reader.hpp"

#include <limits>

#include "sim/scenario/scalar.hpp"

namespace ramp::sim::format {

using yaml::Node;

bool read_value(Checker& c, const Key& k, const Field& f, double& out) { return c.number(f, out, k.bound); }

bool read_value(Checker& c, const Key& k, const Field& f, int& out) {
  return c.integer_in(f, out, k.bound.lo, k.bound.hi);
}

bool read_value(Checker& c, const Key&, const Field& f, std::uint64_t& out) { return c.unsigned_integer(f, out); }

bool read_value(Checker& c, const Key&, const Field& f, bool& out) { return c.boolean(f, out); }

bool read_value(Checker& c, const Key& k, const Field& f, std::string& out) {
  if (!c.text(f, out)) return false;
  if (k.rule && !k.rule->allows(out)) {
    c.error(Checker::at(f), f.path + ": " + shown(out) + " " + k.rule->message);
    return false;
  }
  return true;
}

bool read_value(Checker& c, const Key& k, const Field& f, std::array<double, 2>& out) {
  return k.is_range ? c.range(f, out, k.bound, k.form) : c.pair(f, out, k.bound, k.form);
}

bool read_value(Checker& c, const Key&, const Field& f, Pose& out) {
  std::vector<double> v;
  if (!c.numbers(f, v, 3, 3, {}, "a pose [x, y, theta]")) return false;
  out = {v[0], v[1], v[2]};
  return true;
}

bool read_value(Checker& c, const Key& k, const Field& f, Goal out) {
  std::vector<double> g;
  if (!c.numbers(f, g, 2, 3, k.bound, k.form)) return false;
  out.position = Vec2(g[0], g[1]);
  out.has_theta = g.size() == 3;
  if (out.has_theta) out.theta = g[2];
  return true;
}

bool read_value(Checker& c, const Key& k, const Field& f, TimeOrForever out) {
  const Node& n = *f.node;
  if (n.kind == Node::Kind::scalar && !n.quoted) {
    if (n.value == "forever") {
      out.time = std::numeric_limits<double>::infinity();
      return true;
    }
    double t = 0.0;
    if (parse_double(n.value, t) == Parsed::not_number) {
      c.error(Checker::at(f), f.path + ": expected a time in seconds or 'forever', got " + describe(n));
      return false;
    }
  }
  return c.number(f, out.time, k.bound);
}

bool read_points(Checker& c, const Field& f, std::vector<Vec2>& out, const PointCheck& check) {
  const Node& n = *f.node;
  if (n.kind != Node::Kind::seq || n.items.empty()) {
    c.error(Checker::at(f), f.path + ": expected at least one point [[x, y], ...], got " +
                                (n.kind == Node::Kind::seq ? std::string("no points") : describe(n)));
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    const Field p = Checker::item(f, i);
    std::array<double, 2> v{0, 0};
    if (!c.pair(p, v, {}, "a point [x, y]")) {
      ok = false;
      continue;
    }
    out.emplace_back(v[0], v[1]);
    if (check) ok = check(p, out.back()) && ok;
  }
  return ok;
}

}  // namespace ramp::sim::format
