#include "bridge/ros2/ros2_messages.hpp"

#include <chrono>
#include <cmath>

namespace ramp::bridge::ros2 {

builtin_interfaces_msg_dds__Time_ time_of(double stamp) {
  builtin_interfaces_msg_dds__Time_ t{};
  if (!(stamp > 0.0)) return t;
  double whole = std::floor(stamp);
  auto ns = static_cast<long long>(std::llround((stamp - whole) * 1e9));
  if (ns >= 1000000000LL) {
    whole += 1.0;
    ns -= 1000000000LL;
  }
  t.sec = static_cast<int32_t>(whole);
  t.nanosec = static_cast<uint32_t>(ns);
  return t;
}

double seconds_of(const builtin_interfaces_msg_dds__Time_& t) { return t.sec + t.nanosec * 1e-9; }

double system_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

geometry_msgs_msg_dds__Twist_ twist_message(const Twist& c) {
  geometry_msgs_msg_dds__Twist_ m{};
  m.linear.x = c.v;
  m.angular.z = c.w;
  return m;
}

geometry_msgs_msg_dds__TwistStamped_ twist_stamped_message(const Twist& c, double stamp, const std::string& frame_id) {
  geometry_msgs_msg_dds__TwistStamped_ m{};
  m.header.stamp = time_of(stamp);
  m.header.frame_id = const_cast<char*>(frame_id.c_str());  // written, never changed
  m.twist = twist_message(c);
  return m;
}

Twist twist_of(const geometry_msgs_msg_dds__Twist_& m) { return Twist{m.linear.x, m.angular.z}; }

const dds_topic_descriptor_t& command_type(bool stamped) {
  return stamped ? geometry_msgs_msg_dds__TwistStamped__desc : geometry_msgs_msg_dds__Twist__desc;
}

Twist command_of(const void* sample, bool stamped) {
  return twist_of(stamped ? static_cast<const geometry_msgs_msg_dds__TwistStamped_*>(sample)->twist
                          : *static_cast<const geometry_msgs_msg_dds__Twist_*>(sample));
}

nav_msgs_msg_dds__Odometry_ odometry_message(const PlanarOdometry& o, const std::string& frame_id,
                                             const std::string& child_frame_id) {
  nav_msgs_msg_dds__Odometry_ m{};
  m.header.stamp = time_of(o.stamp);
  m.header.frame_id = const_cast<char*>(frame_id.c_str());
  m.child_frame_id = const_cast<char*>(child_frame_id.c_str());
  m.pose.pose.position.x = o.x;
  m.pose.pose.position.y = o.y;
  m.pose.pose.orientation.x = o.q.x;
  m.pose.pose.orientation.y = o.q.y;
  m.pose.pose.orientation.z = o.q.z;
  m.pose.pose.orientation.w = o.q.w;
  m.twist.twist.linear.x = o.v;
  m.twist.twist.angular.z = o.w;
  return m;
}

PlanarOdometry planar_of(const nav_msgs_msg_dds__Odometry_& m) {
  PlanarOdometry o;
  const auto& p = m.pose.pose;
  o.stamp = seconds_of(m.header.stamp);
  o.x = p.position.x;
  o.y = p.position.y;
  o.q = Quaternion{p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
  o.v = m.twist.twist.linear.x;
  o.w = m.twist.twist.angular.z;
  return o;
}

}  // namespace ramp::bridge::ros2
