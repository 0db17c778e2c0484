#include "sim/scenario/footprint_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ramp::sim {
namespace {

struct Interval {
  double lo, hi;
};

Interval project(const PlacedFootprint& f, const Vec2& axis) {
  if (f.circle) {
    const double c = f.centre.dot(axis);
    return {c - f.radius, c + f.radius};
  }
  Interval r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& v : f.vertices) {
    const double p = v.dot(axis);
    r.lo = std::min(r.lo, p);
    r.hi = std::max(r.hi, p);
  }
  return r;
}

/// Unit normals of a polygon's edges.
void edge_normals(const PlacedFootprint& f, std::vector<Vec2>& axes) {
  const std::size_t n = f.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = f.vertices[(i + 1) % n] - f.vertices[i];
    const double len = e.norm();
    if (len > 0.0) axes.emplace_back(e.y() / len, -e.x() / len);
  }
}

/// Unit axis from a circle's centre to the nearest vertex of a polygon (the circle-polygon axis).
void circle_axis(const PlacedFootprint& circle, const PlacedFootprint& poly, std::vector<Vec2>& axes) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 axis(1.0, 0.0);
  for (const auto& v : poly.vertices) {
    const Vec2 d = v - circle.centre;
    if (d.squaredNorm() < best && d.squaredNorm() > 0.0) best = d.squaredNorm(), axis = d / d.norm();
  }
  axes.push_back(axis);
}

}  // namespace

PlacedFootprint place(const Shape& shape, const Pose& pose) {
  PlacedFootprint f;
  f.centre = Vec2(pose.x, pose.y);
  if (shape.kind == Shape::Kind::circle) {
    f.circle = true;
    f.radius = shape.radius;
    return f;
  }
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const auto& v : shape.vertices()) f.vertices.emplace_back(pose.x + c * v.x() - s * v.y(), pose.y + s * v.x() + c * v.y());
  return f;
}

Bounds bounds(const PlacedFootprint& f) {
  if (f.circle) return {f.centre.x() - f.radius, f.centre.y() - f.radius, f.centre.x() + f.radius, f.centre.y() + f.radius};
  Bounds b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& v : f.vertices) {
    b.x0 = std::min(b.x0, v.x());
    b.y0 = std::min(b.y0, v.y());
    b.x1 = std::max(b.x1, v.x());
    b.y1 = std::max(b.y1, v.y());
  }
  return b;
}

bool overlaps(const PlacedFootprint& a, const PlacedFootprint& b, double tolerance) {
  if (a.circle && b.circle) return (a.centre - b.centre).norm() < a.radius + b.radius - tolerance;
  std::vector<Vec2> axes;
  if (!a.circle) edge_normals(a, axes);
  if (!b.circle) edge_normals(b, axes);
  if (a.circle) circle_axis(a, b, axes);
  if (b.circle) circle_axis(b, a, axes);
  for (const auto& axis : axes) {
    const Interval pa = project(a, axis), pb = project(b, axis);
    if (pa.hi <= pb.lo + tolerance || pb.hi <= pa.lo + tolerance) return false;  // a separating axis
  }
  return true;
}

double distance(const PlacedFootprint& f, const Vec2& p) {
  if (f.circle) return std::max(0.0, (p - f.centre).norm() - f.radius);
  const std::size_t n = f.vertices.size();
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = f.vertices[i];
    const Vec2 e = f.vertices[(i + 1) % n] - a, d = p - a;
    if (e.x() * d.y() - e.y() * d.x() < 0.0) inside = false;  // right of a counter-clockwise edge
    const double t = std::clamp(d.dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (d - t * e).norm());
  }
  return inside ? 0.0 : best;
}

double separation(const PlacedFootprint& a, const PlacedFootprint& b) {
  if (overlaps(a, b, 0.0)) return 0.0;
  if (a.circle && b.circle) return std::max(0.0, (a.centre - b.centre).norm() - a.radius - b.radius);
  if (a.circle) return std::max(0.0, distance(b, a.centre) - a.radius);
  if (b.circle) return std::max(0.0, distance(a, b.centre) - b.radius);
  // Disjoint convex polygons are nearest between a vertex of one and an edge of the other.
  double best = std::numeric_limits<double>::infinity();
  for (const auto& v : a.vertices) best = std::min(best, distance(b, v));
  for (const auto& v : b.vertices) best = std::min(best, distance(a, v));
  return best;
}

}  // namespace ramp::sim
