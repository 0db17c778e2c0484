#pragma once
// `ramp sim-ros --ros 2`: the scenario's Box2D world (bridge/sim_ros_world.hpp) as a ROS 2 base
// on DDS: it reads the robot's commands on bridge.cmd_vel (Twist or TwistStamped, bridge.cmd_type)
// and writes nav_msgs/Odometry of the robot and of every moving obstacle (QoS bridge.odom_qos),
// in domain ROS_DOMAIN_ID. Built only where Cyclone DDS is found; the header needs no DDS headers.

#include "bridge/stop_flag.hpp"
#include "bridge/wall_clock_executive.hpp"
#include "sim/run_summary.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::bridge {

/// Run until the goal, a collision, the scenario's duration or `stop` (a timeout). Throws
/// std::runtime_error if DDS cannot start or for a bad ROS_DOMAIN_ID.
sim::RunSummary run_sim_ros2(const sim::Scenario& sc, StopFlag& stop, const Say& say);

}  // namespace ramp::bridge
