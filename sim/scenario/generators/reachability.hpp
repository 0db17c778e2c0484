#pragma once
// Whether a scene leaves the robot a way from its start to its goal past the static geometry:
// a flood fill over a grid of the world, a cell free when a disc of the robot's circumradius
// (plus a margin) at its centre touches no static obstacle and stays off the walls. Moving
// obstacles are ignored: they move away.

#include <string>

#include "sim/scenario/scenario.hpp"

namespace ramp::sim::gen {

struct Reach {
  bool start_free{false};  ///< the robot's disc at its start touches no static body or wall
  bool goal_free{false};   ///< the same at its goal
  bool reachable{false};   ///< a path of free cells joins them
  /// "" when all three hold, else what does not.
  std::string why() const;
};

/// The flood fill on cells of `cell` metres, the robot's circumradius grown by `margin` [m].
Reach reach(const Scenario& s, double cell = 0.05, double margin = 0.02);

}  // namespace ramp::sim::gen
