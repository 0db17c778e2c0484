#pragma once
// The planar part of a nav_msgs/Odometry, whichever ROS carries it: what the bridge reads of a
// base and `ramp sim-ros` writes. Poses are in the body's own odometry frame (REP-105), the
// twist in the body frame (REP-103); frame ids stay with the transports, which name them after
// the topic (graph_names.hpp).

#include <functional>

#include "bridge/frames.hpp"

namespace ramp::bridge {

struct PlanarOdometry {
  double stamp{0.0};  ///< header.stamp [s since the epoch, ROS time]; 0: unset
  double x{0.0};      ///< pose.pose.position.x [m]
  double y{0.0};      ///< pose.pose.position.y [m]
  Quaternion q;       ///< pose.pose.orientation
  double v{0.0};      ///< twist.twist.linear.x [m/s]
  double w{0.0};      ///< twist.twist.angular.z [rad/s]

  /// False if any value the bridge reads is NaN or infinite.
  bool finite() const;
};

/// The ROS clock of a transport [s since the epoch]: ros::Time::now() on ROS 1, the system clock on ROS 2.
using RosClock = std::function<double()>;

/// Seconds since `stamp` at `now` (both [s since the epoch]); 0 for an unset stamp or one in the future.
double stamp_age(double stamp, double now);

/// A world-frame state as odometry in `frame` (the body's odometry frame), stamped `stamp`.
PlanarOdometry odometry_of(const OdomFrame& frame, const BodyState& s, double stamp);

}  // namespace ramp::bridge
