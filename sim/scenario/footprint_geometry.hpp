#pragma once
// Exact geometry of footprints placed in the world, in double precision: bounds and overlap of
// convex polygons and circles (separating axes), distance of a point. Used to check a
// scenario's start state and a generated scene's free space.

#include <vector>

#include "planner/types.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

/// A footprint at a pose, in world coordinates.
struct PlacedFootprint {
  bool circle{false};
  Vec2 centre{0.0, 0.0};       ///< [m]
  double radius{0.0};          ///< circle radius [m]
  std::vector<Vec2> vertices;  ///< polygon, counter-clockwise [m]
};

/// Axis-aligned bounds [m].
struct Bounds {
  double x0, y0, x1, y1;
};

PlacedFootprint place(const Shape& shape, const Pose& pose);
Bounds bounds(const PlacedFootprint& f);

/// True when the interiors of a and b intersect by more than `tolerance` [m] along every
/// separating axis: footprints that only touch do not overlap.
bool overlaps(const PlacedFootprint& a, const PlacedFootprint& b, double tolerance = 1e-9);

/// Distance from a point to a footprint [m]; 0 inside it.
double distance(const PlacedFootprint& f, const Vec2& p);

/// Distance between two footprints [m]; 0 when they overlap or touch.
double separation(const PlacedFootprint& a, const PlacedFootprint& b);

}  // namespace ramp::sim
