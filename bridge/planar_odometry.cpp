#include "bridge/planar_odometry.hpp"

#include <cmath>

namespace ramp::bridge {

bool PlanarOdometry::finite() const {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) &&
         std::isfinite(q.w) && std::isfinite(v) && std::isfinite(w);
}

double stamp_age(double stamp, double now) {
  if (stamp == 0.0) return 0.0;
  const double age = now - stamp;
  return age > 0.0 ? age : 0.0;
}

PlanarOdometry odometry_of(const OdomFrame& frame, const BodyState& s, double stamp) {
  const Pose p = frame.to_odom(s.pose);
  PlanarOdometry m;
  m.stamp = stamp;
  m.x = p.x;
  m.y = p.y;
  m.q = quaternion_of_yaw(p.theta);
  m.v = s.v;
  m.w = s.w;
  return m;
}

}  // namespace ramp::bridge
