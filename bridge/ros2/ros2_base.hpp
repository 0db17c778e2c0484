#pragma once
// The ROS 2 backend of the bridge, on DDS (Cyclone DDS) without a ROS 2 install: a participant
// in domain ROS_DOMAIN_ID writing the robot's commands on bridge.cmd_vel (geometry_msgs/Twist or
// TwistStamped, bridge.cmd_type; ROS 2's default QoS) and reading nav_msgs/Odometry of the
// robot and of each moving obstacle (QoS bridge.odom_qos), topics mangled as ROS 2 does
// ("/cmd_vel" is "rt/cmd_vel"). Frames, stamps and checks are the ROS 1 backend's
// (bridge/odometry_inbox.hpp). Built only where Cyclone DDS is found (RAMP_HAVE_ROS2); the
// header itself needs no DDS headers.

#include <memory>

#include "bridge/base.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::bridge {

class Ros2Base : public Base {
 public:
  /// Join the domain and create the endpoints; throws std::runtime_error if Cyclone DDS cannot
  /// start (a bad CYCLONEDDS_URI, say) or ROS_DOMAIN_ID is bad.
  explicit Ros2Base(const sim::Scenario& sc);
  /// Sends zero velocity for a moment (so the last command reaches the base), then leaves the domain.
  ~Ros2Base() override;

  void send(const Twist& cmd) override;
  OdometrySample robot() const override;
  void obstacles(std::vector<ObstacleSample>& out) const override;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ramp::bridge
