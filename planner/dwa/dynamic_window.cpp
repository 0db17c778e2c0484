#include "planner/dwa/dynamic_window.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::planner {

VelocityWindow dynamic_window(const Twist& now, const Limits& limits, double v_min, double period) {
  const double v_floor = std::clamp(v_min, -limits.v, limits.v);
  const double dv = limits.a * period, dw = limits.alpha * period;
  VelocityWindow win;
  win.v_lo = std::clamp(now.v - dv, v_floor, limits.v);
  win.v_hi = std::clamp(now.v + dv, v_floor, limits.v);
  win.w_lo = std::clamp(now.w - dw, -limits.w, limits.w);
  win.w_hi = std::clamp(now.w + dw, -limits.w, limits.w);
  return win;
}

bool admissible(const Twist& c, double dist, double angle, const Limits& limits) {
  // sqrt(2 d a) of +inf is +inf: nothing on the arc admits every velocity.
  return std::abs(c.v) <= std::sqrt(2.0 * dist * limits.a) && std::abs(c.w) <= std::sqrt(2.0 * angle * limits.alpha);
}

}  // namespace ramp::planner
