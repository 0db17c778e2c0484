#pragma once
// What the sections' readers share while one scenario is read: where bodies may be once the
// world is valid, the robot's shape and limits (the obstacles' defaults), the bodies placed
// for the overlap check at the end.

#include <optional>
#include <vector>

#include "sim/scenario/field_reader.hpp"
#include "sim/scenario/geometry_checks.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim::format {

struct ReadContext {
  explicit ReadContext(Checker& checker) : c(checker) {}
  Checker& c;
  std::optional<WorldRegions> world;  ///< set when the world is valid
  Shape robot_shape;                  ///< the obstacles' default shape
  bool robot_shape_ok{true};
  Limits robot_limits;                ///< the obstacles' default limits
  Placed robot;
  std::vector<Placed> obstacles;      ///< one per obstacle, in order
};

/// world: (required); sets ctx.world when it is valid.
bool read_world(ReadContext& ctx, const Field& f, WorldSpec& w);
/// robot: (required), its start and goal inside the world, placed.
bool read_robot(ReadContext& ctx, const Field& f, RobotSpec& r);
/// obstacles: each with the robot's shape and limits as defaults, named uniquely, placed.
bool read_obstacles(ReadContext& ctx, const Field& f, std::vector<ObstacleSpec>& out);

}  // namespace ramp::sim::format
