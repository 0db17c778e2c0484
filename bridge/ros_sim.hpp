#pragma once
// `ramp sim-ros`: the scenario's Box2D world (SimBase) as a ROS 1 base, paced by the wall clock:
// it subscribes the robot's command topic and publishes nav_msgs/Odometry of the robot (with
// the scenario's motion error) and of every moving obstacle, each in its own odometry frame
// (origin at the body's start pose), at bridge.sim_odom_hz. Its clock starts with the first
// command. Built only where ROS is found; the header needs no ROS headers.

#include "bridge/stop_flag.hpp"
#include "bridge/wall_clock_executive.hpp"
#include "sim/run_summary.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::bridge {

/// Run until the goal, a collision, the scenario's duration or `stop` (a timeout). Throws
/// std::runtime_error if ROS cannot start (no master within bridge.startup_timeout).
sim::RunSummary run_sim_ros(const sim::Scenario& sc, StopFlag& stop, const Say& say);

}  // namespace ramp::bridge
