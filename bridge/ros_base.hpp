#pragma once
// The ROS 1 backend of the bridge: publishes geometry_msgs/Twist on the robot's command topic,
// subscribes nav_msgs/Odometry of the robot and of each moving obstacle (topics from the
// scenario's bridge: block). Each odometry frame is placed in the world by that body's start
// pose (bridge.odom_origin); poses follow REP-103, twists are in the body frame. Built only
// where ROS is found (RAMP_HAVE_ROS); the header itself needs no ROS headers.

#include <memory>

#include "bridge/base.hpp"
#include "bridge/stop_flag.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::bridge {

class RosBase : public Base {
 public:
  /// Start the node bridge.node and connect (waits up to bridge.startup_timeout for the
  /// master, or until `stop`); throws std::runtime_error if it cannot.
  RosBase(const sim::Scenario& sc, StopFlag& stop);
  /// Sends zero velocity for a moment (so the last command reaches the base), then shuts down.
  ~RosBase() override;

  void send(const Twist& cmd) override;
  OdometrySample robot() const override;
  void obstacles(std::vector<ObstacleSample>& out) const override;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ramp::bridge
