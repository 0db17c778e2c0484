#pragma once
// The ROS 2 messages of the bridge as the C structs idlc generates from bridge/ros2/idl/, and
// their conversion to the bridge's own types. Frame ids are char* in the structs: a message
// built here points into strings its caller keeps alive while it is written.

#include <string>

#include "bridge/planar_odometry.hpp"
#include "planner/types.hpp"
#include "ros2_idl/geometry_msgs.h"
#include "ros2_idl/nav_msgs.h"

namespace ramp::bridge::ros2 {

/// builtin_interfaces/Time of a stamp [s since the epoch] (rounded to the nanosecond).
builtin_interfaces_msg_dds__Time_ time_of(double stamp);
/// [s since the epoch]
double seconds_of(const builtin_interfaces_msg_dds__Time_& t);
/// The system clock [s since the epoch]: ROS 2's time (RCL_ROS_TIME without sim time).
double system_seconds();

/// geometry_msgs/Twist: linear.x = v [m/s], angular.z = w [rad/s], the rest 0.
geometry_msgs_msg_dds__Twist_ twist_message(const Twist& c);
/// geometry_msgs/TwistStamped: the Twist, stamped `stamp` in frame `frame_id`.
geometry_msgs_msg_dds__TwistStamped_ twist_stamped_message(const Twist& c, double stamp, const std::string& frame_id);
/// v = linear.x, w = angular.z.
Twist twist_of(const geometry_msgs_msg_dds__Twist_& m);

/// The type on a command topic: geometry_msgs/TwistStamped if `stamped`, else geometry_msgs/Twist.
const dds_topic_descriptor_t& command_type(bool stamped);
/// The command in a sample of command_type(stamped).
Twist command_of(const void* sample, bool stamped);

/// nav_msgs/Odometry of planar odometry, in frame `frame_id` of body `child_frame_id`;
/// covariances 0 (unknown).
nav_msgs_msg_dds__Odometry_ odometry_message(const PlanarOdometry& o, const std::string& frame_id,
                                             const std::string& child_frame_id);
PlanarOdometry planar_of(const nav_msgs_msg_dds__Odometry_& m);

}  // namespace ramp::bridge::ros2
