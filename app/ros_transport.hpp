#pragma once
// Which ROS carries `ramp bridge` and `ramp sim-ros` (--ros 1, the default, or --ros 2), and
// what each needs: whether this ramp was built with it, what the scenario and the environment
// must be for it, and its base and simulated world.

#include <memory>
#include <string>
#include <vector>

#include "bridge/base.hpp"
#include "bridge/stop_flag.hpp"
#include "bridge/wall_clock_executive.hpp"
#include "sim/run_summary.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::app {

/// Why `ramp CMD --ros ros` cannot run in this build ("" if it can): built without that ROS.
std::string ros_missing(int ros, const std::string& cmd);

/// What keeps `sc` from running over that ROS as node `node`, a line each (empty: nothing):
/// ROS 1 carries no TwistStamped; ROS 2 needs a good ROS_DOMAIN_ID and ROS 2 topic names.
std::vector<std::string> ros_problems(const sim::Scenario& sc, int ros, const std::string& node);

/// The robot's base over that ROS; throws std::runtime_error if it cannot connect.
std::unique_ptr<bridge::Base> make_ros_base(const sim::Scenario& sc, int ros, bridge::StopFlag& stop);

/// `ramp sim-ros` over that ROS (bridge/ros_sim.hpp, bridge/ros2/ros2_sim.hpp).
sim::RunSummary run_ros_sim(const sim::Scenario& sc, int ros, bridge::StopFlag& stop, const bridge::Say& say);

}  // namespace ramp::app
