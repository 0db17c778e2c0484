#pragma once
// The obstacles' future for a clairvoyant planner: the scenario's world run without the robot
// (its body left out, sim/plant_options.hpp) for the whole duration, every obstacle's pose
// recorded at every physics step. The same seed gives the same scripts, so this is exactly
// what the obstacles do in a run of the scenario as long as the robot touches none of them.

#include <memory>

#include "planner/oracle/obstacle_future.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

std::shared_ptr<const planner::ObstacleFuture> record_obstacle_future(const Scenario& scenario);

}  // namespace ramp::sim
