#pragma once
// The format's geometric rules, checked by the loader with exact double-precision geometry:
// polygons convex and counter-clockwise, centres and footprints where the world allows them,
// no two bodies overlapping at the start. JSON Schema cannot express these: loader only.

#include <optional>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/scenario/field_reader.hpp"
#include "sim/scenario/footprint_geometry.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim::format {

constexpr double kTolerance = 1e-9;  ///< geometric tolerance of containment and overlap [m]

/// A closed axis-aligned region [x0, x1] x [y0, y1] [m].
struct Region {
  double x0, y0, x1, y1;
  bool contains(double x, double y) const;
  bool contains(const Bounds& b) const;
  std::string str() const;  ///< "[x0, x1] x [y0, y1]"
};

/// Where bodies may be in a valid world.
struct WorldRegions {
  bool walls{false};
  Region region;  ///< [0, w] x [0, h]
  Region grown;   ///< the region grown by the margin
};

/// A body placed at its start, for the overlap checks.
struct Placed {
  bool ok{false};
  PlacedFootprint footprint;
  Bounds box{0, 0, 0, 0};
  yaml::Mark mark;   ///< its start
  std::string what;  ///< "the robot", "obstacle 'ob1'"
};

/// What is wrong with a polygon's vertices, if anything.
struct PolygonProblem {
  enum class Kind { close_vertices, clockwise, not_convex, self_crossing };
  Kind kind;
  std::size_t vertex{0};  ///< close_vertices: the second of the two; not_convex: the first that does not turn left
};
std::optional<PolygonProblem> check_polygon(const std::vector<Vec2>& p, double min_edge);

/// A centre inside `region`; an error naming `what` if not.
bool centre_inside(Checker& c, const Field& f, const Pose& p, const Region& region, const std::string& what);

/// Place a body for the overlap checks after checking that its footprint lies where it must.
void place_body(Checker& c, const std::optional<WorldRegions>& world, Placed& b, const Field& start,
                const Shape& shape, const Pose& pose);

/// Bodies must not overlap at the start: each obstacle against the robot and the ones before it.
void check_start_state(Checker& c, const Placed& robot, const std::vector<Placed>& obstacles);

}  // namespace ramp::sim::format
