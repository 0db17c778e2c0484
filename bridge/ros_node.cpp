#include "bridge/ros_node.hpp"

#include <stdexcept>

namespace ramp::bridge {

RosNode::RosNode(const std::string& name, double timeout, StopFlag& stop) {
  ros::M_string remappings;
  ros::init(remappings, name, ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  const double until = steady_seconds() + timeout;
  ros::master::setRetryTimeout(ros::WallDuration(0.5));
  while (!ros::master::check()) {
    if (stop.wait_until(steady_seconds() + 0.1)) throw std::runtime_error("stopped while waiting for the ROS master");
    if (steady_seconds() > until)
      throw std::runtime_error("no ROS master at " + ros::master::getURI() + " (is roscore running? ROS_MASTER_URI?)");
  }
  nh_ = std::make_unique<ros::NodeHandle>();
}

RosNode::~RosNode() {
  if (spinner_) spinner_->stop();
  nh_.reset();
  ros::shutdown();
}

void RosNode::stop_spinning() {
  if (spinner_) spinner_->stop();
}

void RosNode::spin() {
  spinner_ = std::make_unique<ros::AsyncSpinner>(1);
  spinner_->start();
}

}  // namespace ramp::bridge
