#include "bridge/ros_sim.hpp"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>

#include "bridge/graph_names.hpp"
#include "bridge/ros_node.hpp"
#include "bridge/sim_ros_world.hpp"

namespace ramp::bridge {

namespace {

constexpr int kQueue = 5;  ///< [messages]

/// One body's odometry topic.
struct OdomOut {
  ros::Publisher pub;
  nav_msgs::Odometry msg;

  void publish(const PlanarOdometry& o) {
    msg.header.stamp = ros::Time(o.stamp);
    msg.pose.pose.position.x = o.x;
    msg.pose.pose.position.y = o.y;
    msg.pose.pose.orientation.x = o.q.x;
    msg.pose.pose.orientation.y = o.q.y;
    msg.pose.pose.orientation.z = o.q.z;
    msg.pose.pose.orientation.w = o.q.w;
    msg.twist.twist.linear.x = o.v;
    msg.twist.twist.angular.z = o.w;
    pub.publish(msg);
  }
};

}  // namespace

sim::RunSummary run_sim_ros(const sim::Scenario& sc, StopFlag& stop, const Say& say) {
  RosNode node(sc.bridge.node + "_sim", sc.bridge.startup_timeout, stop);
  ros::NodeHandle& nh = node.handle();
  SimRosWorld world(sc, say);

  const auto out = [&](const std::string& topic) {
    OdomOut o{nh.advertise<nav_msgs::Odometry>(topic, kQueue), {}};
    o.msg.header.frame_id = frame_of(topic);
    o.msg.child_frame_id = child_frame_of(topic);
    return o;
  };
  OdomOut robot = out(sc.bridge.odom);
  std::vector<OdomOut> obstacles;  // one per scenario obstacle; static ones never publish
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i)
    obstacles.push_back(sc.obstacles[i].is_static ? OdomOut{} : out(sc.bridge.obstacle_odom[i]));

  const ros::Subscriber sub = nh.subscribe<geometry_msgs::Twist>(
      sc.bridge.cmd_vel, kQueue,
      [&](const geometry_msgs::TwistConstPtr& m) { world.command(m->linear.x, m->angular.z); }, ros::VoidConstPtr(),
      ros::TransportHints().tcpNoDelay());
  node.spin();

  const sim::RunSummary sum = world.run(
      stop, [] { return ros::Time::now().toSec(); },
      [&](const SimRosWorld::Body& b, const PlanarOdometry& o) { (b.robot ? robot : obstacles[b.index]).publish(o); });
  node.stop_spinning();
  return sum;
}

}  // namespace ramp::bridge
