// Reading a shape: one alternative of OneOf<Shape>; a polygon checked for convexity.

#include "sim/scenario/block_reader.hpp"
#include "sim/scenario/geometry_checks.hpp"
#include "sim/scenario/sections/shape.hpp"

namespace ramp::sim::format {

using yaml::Node;

bool read_value(Checker& c, const Key&, const Field& f, Shape& out) {
  const Block& b = block<Shape>();
  if (!c.map(f, b, b.what)) return false;
  const Node& n = *f.node;
  if (n.keys.size() != 1) {
    c.error(n.mark, f.path + ": a shape has exactly one of " + join(b.keys()) +
                        (n.keys.empty() ? std::string() : " (got " + join(n.keys) + ")"));
    return false;
  }
  const Field v = Checker::get(f, n.keys[0]);
  Shape s;
  bool ok = false;  // an unknown key is reported by map()
  OneOf<Shape>::alternatives(s, [&](const Key& k, Shape::Kind kind, auto&& field) {
    if (n.keys[0] != k.name) return;
    s.kind = kind;
    ok = read_value(c, k, v, field);
  });
  if (ok) out = s;
  return ok;
}

bool read_value(Checker& c, const Key&, const Field& f, Polygon out) {
  const Node& n = *f.node;
  if (n.kind != Node::Kind::seq || n.items.size() < 3 || n.items.size() > 8) {
    const std::string got = n.kind == Node::Kind::seq ? std::to_string(n.items.size()) + " vertices" : describe(n);
    c.error(Checker::at(f), f.path + ": expected 3 to 8 vertices [[x, y], ...], got " + got);
    return false;
  }
  std::vector<Vec2> p;
  bool ok = true;
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    std::array<double, 2> v{0, 0};
    ok = c.pair(Checker::item(f, i), v, {}, "a vertex [x, y]") && ok;
    p.emplace_back(v[0], v[1]);
  }
  if (!ok) return false;
  if (const auto problem = check_polygon(p, kMinSize)) {
    using K = PolygonProblem::Kind;
    const std::size_t i = problem->vertex;
    switch (problem->kind) {
      case K::close_vertices:
        c.error(Checker::item(f, i).node->mark, f.path + ": vertices " + std::to_string((i + p.size() - 1) % p.size()) +
                                                    " and " + std::to_string(i) + " are closer than " + num(kMinSize) +
                                                    " m");
        break;
      case K::clockwise: c.error(n.mark, f.path + ": vertices are clockwise; list them counter-clockwise"); break;
      case K::not_convex:
        c.error(Checker::item(f, i).node->mark,
                f.path + ": not convex (vertex " + std::to_string(i) + " does not turn left)");
        break;
      case K::self_crossing: c.error(n.mark, f.path + ": not convex (the outline crosses itself)"); break;
    }
    return false;
  }
  out.vertices = p;
  return true;
}

}  // namespace ramp::sim::format
