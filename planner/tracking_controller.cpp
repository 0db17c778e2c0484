#include "planner/tracking_controller.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::planner {

Twist track(const TrackingReference& ref, const Pose& odom, const Limits& limits, const TrackingParams& k) {
  const double dx = ref.pose.x - odom.x, dy = ref.pose.y - odom.y;
  const double c = std::cos(odom.theta), s = std::sin(odom.theta);
  const double ex = c * dx + s * dy;
  const double ey = -s * dx + c * dy;
  const double eth = wrap_angle(ref.pose.theta - odom.theta);
  Twist cmd;
  cmd.v = ref.v * std::cos(eth) + k.kx * ex;
  cmd.w = ref.w + ref.v * (k.ky * ey + k.kth * std::sin(eth));
  if (std::abs(ref.v) < 1e-6) cmd.w += k.kw_rest * eth;  // standing reference: hold its heading
  return saturate_twist(cmd, limits);
}

Twist keep_turning_radius(const Twist& cmd, const Twist& now, const Limits& limits) {
  const double r = limits.min_radius;
  const double v_floor = std::abs(now.w) * r;  // the speed at which the turn rate is on the radius
  Twist out = cmd;
  if (std::abs(now.v) > 1e-9 && std::abs(now.v) < v_floor) {
    const double dir = now.v > 0.0 ? 1.0 : -1.0;
    out.v = dir * std::max(dir * cmd.v, v_floor);
  }
  const double w_max = std::abs(now.v) / r;
  out.w = std::clamp(out.w, -w_max, w_max);
  return out;
}

}  // namespace ramp::planner
