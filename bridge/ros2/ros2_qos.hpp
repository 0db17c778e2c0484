#pragma once
// The ROS 2 QoS profiles of the bridge's topics: ROS 2's defaults for commands; for odometry
// the defaults or the sensor-data profile (bridge.odom_qos), as the base's driver publishes it.

#include "sim/scenario/scenario.hpp"

namespace ramp::bridge::ros2 {

/// The part of a ROS 2 QoS profile that differs between the profiles the bridge uses; every
/// other policy is ROS 2's default (volatile durability, automatic liveliness, no deadline).
struct QosProfile {
  bool reliable{true};  ///< reliable (true) or best effort
  int depth{10};        ///< keep-last history depth [messages]

  /// rmw_qos_profile_default: reliable, volatile, keep last 10.
  static QosProfile ros_default() { return {true, 10}; }
  /// rmw_qos_profile_sensor_data: best effort, volatile, keep last 5.
  static QosProfile sensor_data() { return {false, 5}; }
};

/// The profile of every odometry topic of the scenario (bridge.odom_qos).
inline QosProfile odometry_qos(const sim::Scenario& sc) {
  return sc.bridge.odom_qos == sim::BridgeSpec::OdomQos::sensor_data ? QosProfile::sensor_data()
                                                                      : QosProfile::ros_default();
}

}  // namespace ramp::bridge::ros2
