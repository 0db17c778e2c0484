#pragma once
// A ROS 1 node of `ramp bridge` or `ramp sim-ros`: roscpp started without its SIGINT handler
// (SignalWatch owns the signals), connected to the master, with one callback thread.
// Included only by bridge/ros_*.cpp.

#include <memory>
#include <string>

#include <ros/ros.h>

#include "bridge/base.hpp"
#include "bridge/stop_flag.hpp"

namespace ramp::bridge {

class RosNode {
 public:
  /// Start roscpp as node `name` and wait up to `timeout` [s] for the master at
  /// $ROS_MASTER_URI (or until `stop`). Throws std::runtime_error if it cannot.
  RosNode(const std::string& name, double timeout, StopFlag& stop);
  /// Stops the callback thread and shuts roscpp down.
  ~RosNode();
  RosNode(const RosNode&) = delete;
  RosNode& operator=(const RosNode&) = delete;

  ros::NodeHandle& handle() { return *nh_; }
  /// Start delivering messages to callbacks (after subscribing).
  void spin();
  /// Stop delivering them (before the callbacks' objects go away).
  void stop_spinning();

 private:
  std::unique_ptr<ros::NodeHandle> nh_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace ramp::bridge
