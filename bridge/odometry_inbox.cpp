#include "bridge/odometry_inbox.hpp"

#include <cstdio>
#include <utility>

namespace ramp::bridge {

OdometryInbox::OdometryInbox(const sim::Scenario& sc, RosClock clock)
    : sc_(sc), clock_(std::move(clock)), robot_frame_(sc.robot.start, sc.bridge.odom_origin) {
  frames_.reserve(sc.obstacles.size());
  for (const auto& o : sc.obstacles) frames_.emplace_back(o.start, sc.bridge.odom_origin);
}

bool OdometryInbox::convert(const PlanarOdometry& m, OdomFrame& frame, const std::string& topic, BodyState& out,
                            double& received) {
  received = steady_seconds();
  if (!m.finite()) {
    if (!warned_nonfinite_)
      std::fprintf(stderr, "bridge: ignoring odometry with non-finite values on %s\n", topic.c_str());
    warned_nonfinite_ = true;
    return false;
  }
  out.pose = frame.to_world(Pose{m.x, m.y, yaw_of(m.q)});
  out.v = m.v;
  out.w = m.w;
  out.t = received - (sc_.bridge.use_stamps ? stamp_age(m.stamp, clock_()) : 0.0);
  return true;
}

void OdometryInbox::robot_message(const PlanarOdometry& m) {
  std::lock_guard<std::mutex> l(m_);
  BodyState s;
  double received = 0.0;
  if (!convert(m, robot_frame_, sc_.bridge.odom, s, received)) return;
  robot_.state = s;
  robot_.received = received;
  ++robot_.seq;
}

void OdometryInbox::obstacle_message(std::size_t index, const PlanarOdometry& m) {
  std::lock_guard<std::mutex> l(m_);
  ObstacleSample o;
  o.index = static_cast<int>(index);
  if (!convert(m, frames_[index], sc_.bridge.obstacle_odom[index], o.state, o.received)) return;
  for (auto& e : obstacles_)
    if (e.index == o.index) {
      e = o;
      return;
    }
  obstacles_.push_back(o);
}

OdometrySample OdometryInbox::robot() const {
  std::lock_guard<std::mutex> l(m_);
  return robot_;
}

void OdometryInbox::obstacles(std::vector<ObstacleSample>& out) const {
  std::lock_guard<std::mutex> l(m_);
  out = obstacles_;
}

}  // namespace ramp::bridge
