#pragma once
// The exact future of every obstacle, for a clairvoyant planner (the oracle): each obstacle's
// footprint and its pose at every physics step of the run, recorded from the scenario's world
// run without the robot (sim/obstacle_future_recorder.hpp). Exact for a run in which the robot
// touches no obstacle. Plain data, no Box2D.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "planner/types.hpp"

namespace ramp::planner {

struct ObstacleFuture {
  double dt{0.01};                    ///< time between steps: the physics step [s]
  int step_count{0};                  ///< steps recorded: k = 0 .. step_count - 1 (k = 0: the start)
  std::vector<Footprint> footprints;  ///< per obstacle, body frame
  std::vector<Pose> poses;            ///< poses[k * count() + i]: obstacle i at t = k dt

  int count() const { return static_cast<int>(footprints.size()); }
  /// Pose of obstacle i after k steps; beyond the recording, its last pose.
  const Pose& pose(int k, int i) const {
    const int last = std::max(0, step_count - 1);
    return poses[static_cast<std::size_t>(std::clamp(k, 0, last)) * footprints.size() + static_cast<std::size_t>(i)];
  }
};

}  // namespace ramp::planner
