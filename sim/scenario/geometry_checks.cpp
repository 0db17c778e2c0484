#include "sim/scenario/geometry_checks.hpp"

#include <cmath>

#include "sim/scenario/value_text.hpp"

namespace ramp::sim::format {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string str(const Bounds& b) {
  return "[" + num(b.x0) + ", " + num(b.x1) + "] x [" + num(b.y0) + ", " + num(b.y1) + "]";
}

}  // namespace

bool Region::contains(double x, double y) const {
  return x >= x0 - kTolerance && x <= x1 + kTolerance && y >= y0 - kTolerance && y <= y1 + kTolerance;
}
bool Region::contains(const Bounds& b) const { return contains(b.x0, b.y0) && contains(b.x1, b.y1); }
std::string Region::str() const { return "[" + num(x0) + ", " + num(x1) + "] x [" + num(y0) + ", " + num(y1) + "]"; }

std::optional<PolygonProblem> check_polygon(const std::vector<Vec2>& p, double min_edge) {
  const std::size_t m = p.size();
  for (std::size_t i = 0; i < m; ++i)
    if ((p[(i + 1) % m] - p[i]).norm() < min_edge) return PolygonProblem{PolygonProblem::Kind::close_vertices, (i + 1) % m};
  int right = 0;
  double turning = 0.0;  // sum of exterior angles [rad]: 2 pi for a simple convex polygon
  std::size_t first_right = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 e0 = p[(i + 1) % m] - p[i], e1 = p[(i + 2) % m] - p[(i + 1) % m];
    const double c = cross(e0, e1);
    if (!(c > 0.0) && right++ == 0) first_right = (i + 1) % m;
    turning += std::atan2(c, e0.dot(e1));
  }
  if (right == static_cast<int>(m)) return PolygonProblem{PolygonProblem::Kind::clockwise, 0};
  if (right > 0) return PolygonProblem{PolygonProblem::Kind::not_convex, first_right};
  if (turning > 2.0 * kPi + 1e-6) return PolygonProblem{PolygonProblem::Kind::self_crossing, 0};
  return std::nullopt;
}

bool centre_inside(Checker& c, const Field& f, const Pose& p, const Region& region, const std::string& what) {
  if (region.contains(p.x, p.y)) return true;
  c.error(Checker::at(f), f.path + ": (" + num(p.x) + ", " + num(p.y) + ") is outside " + what + " " + region.str());
  return false;
}

void place_body(Checker& c, const std::optional<WorldRegions>& world, Placed& b, const Field& start,
                const Shape& shape, const Pose& pose) {
  b.footprint = place(shape, pose);
  b.box = bounds(b.footprint);
  b.mark = Checker::at(start);
  b.ok = true;
  if (!world) return;
  if (world->walls && !world->region.contains(b.box)) {
    c.error(b.mark, start.path + ": " + b.what + " overlaps the walls at the start: its footprint " + str(b.box) +
                        " must lie inside the world " + world->region.str() + " when walls: true");
    b.ok = false;
  } else if (!world->grown.contains(b.box)) {
    c.error(b.mark, start.path + ": " + b.what + "'s footprint " + str(b.box) +
                        " reaches outside the world grown by its margin " + world->grown.str());
    b.ok = false;
  }
}

void check_start_state(Checker& c, const Placed& robot, const std::vector<Placed>& obstacles) {
  const auto clash = [&](const Placed& a, const Placed& b) {
    return a.ok && b.ok && a.box.x0 < b.box.x1 && b.box.x0 < a.box.x1 && a.box.y0 < b.box.y1 && b.box.y0 < a.box.y1 &&
           overlaps(a.footprint, b.footprint, kTolerance);
  };
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Placed& o = obstacles[i];
    const std::string where = dotted(dotted("obstacles", i), "start") + ": " + o.what;
    if (clash(o, robot)) c.error(o.mark, where + " overlaps the robot at the start");
    for (std::size_t j = 0; j < i; ++j)
      if (clash(o, obstacles[j])) c.error(o.mark, where + " overlaps " + obstacles[j].what + " at the start");
  }
}

}  // namespace ramp::sim::format
