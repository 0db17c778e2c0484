#include "bridge/ros_base.hpp"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>

#include "bridge/odometry_inbox.hpp"
#include "bridge/ros_node.hpp"
#include "bridge/zero_linger.hpp"

namespace ramp::bridge {

namespace {
constexpr int kQueue = 5;  ///< subscriber and publisher queues [messages]

PlanarOdometry planar(const nav_msgs::Odometry& m) {
  PlanarOdometry o;
  const auto& p = m.pose.pose;
  o.stamp = m.header.stamp.toSec();
  o.x = p.position.x;
  o.y = p.position.y;
  o.q = Quaternion{p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
  o.v = m.twist.twist.linear.x;
  o.w = m.twist.twist.angular.z;
  return o;
}
}  // namespace

class RosBase::Impl {
 public:
  Impl(const sim::Scenario& sc, StopFlag& stop)
      : node_(sc.bridge.node, sc.bridge.startup_timeout, stop), inbox_(sc, [] { return ros::Time::now().toSec(); }) {
    ros::NodeHandle& nh = node_.handle();
    pub_ = nh.advertise<geometry_msgs::Twist>(sc.bridge.cmd_vel, kQueue);
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    subs_.push_back(nh.subscribe<nav_msgs::Odometry>(
        sc.bridge.odom, kQueue, [this](const nav_msgs::OdometryConstPtr& m) { inbox_.robot_message(planar(*m)); },
        ros::VoidConstPtr(), hints));
    for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
      if (sc.obstacles[i].is_static) continue;
      const auto on_message = [this, i](const nav_msgs::OdometryConstPtr& m) {
        inbox_.obstacle_message(i, planar(*m));
      };
      subs_.push_back(nh.subscribe<nav_msgs::Odometry>(sc.bridge.obstacle_odom[i], kQueue, on_message,
                                                       ros::VoidConstPtr(), hints));
    }
    node_.spin();
  }

  ~Impl() {
    linger_zero([this](const Twist& z) { send(z); });
    node_.stop_spinning();
  }

  void send(const Twist& c) {
    geometry_msgs::Twist m;
    m.linear.x = c.v;
    m.angular.z = c.w;
    pub_.publish(m);
  }

  OdometrySample robot() const { return inbox_.robot(); }
  void obstacles(std::vector<ObstacleSample>& out) const { inbox_.obstacles(out); }

 private:
  RosNode node_;
  OdometryInbox inbox_;  // ~Impl stops the callbacks before it goes
  ros::Publisher pub_;
  std::vector<ros::Subscriber> subs_;
};

RosBase::RosBase(const sim::Scenario& sc, StopFlag& stop) : impl_(std::make_unique<Impl>(sc, stop)) {}
RosBase::~RosBase() = default;
void RosBase::send(const Twist& cmd) { impl_->send(cmd); }
OdometrySample RosBase::robot() const { return impl_->robot(); }
void RosBase::obstacles(std::vector<ObstacleSample>& out) const { impl_->obstacles(out); }

}  // namespace ramp::bridge
