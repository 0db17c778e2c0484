#pragma once
// ROS graph names, the part every transport shares: frame ids named after topics, and name
// resolution (ROS 1's roscpp resolves names itself; the ROS 2 transport, which has no ROS
// client library, resolves them here the same way).

#include <string>

namespace ramp::bridge {

/// "odom" for topic "odom", "ob1/odom" for "/ob1/odom": a frame id named after a topic.
std::string frame_of(const std::string& topic);
/// The child frame of an odometry topic: "base_footprint" in the topic's namespace.
std::string child_frame_of(const std::string& topic);

/// The fully qualified name of `name` for node `node` in namespace `ns` (as ROS_NAMESPACE;
/// "" is the root): "/x" stays, "x" becomes "<ns>/x", "~x" and "~/x" become "<ns>/<node>/x".
std::string resolve_name(const std::string& name, const std::string& ns, const std::string& node);

/// Why a fully qualified name is no ROS 2 topic name ("" if it is one): ROS 2 allows fewer
/// names than ROS 1 (no token may start with a digit).
std::string ros2_name_problem(const std::string& resolved);

}  // namespace ramp::bridge
