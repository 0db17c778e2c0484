#pragma once
// One physics step of a differential drive as the world takes it (sim/world.cpp): the forward
// speed and the turn rate move toward their targets by at most a dt and alpha dt, then the pose
// advances with the new speeds along the heading the step began with (Box2D's semi-implicit
// Euler). The oracle plans with it, so the world can replay its plan step by step.

#include <algorithm>
#include <cmath>

#include "planner/types.hpp"

namespace ramp::planner {

/// Pose and speeds of a drive; theta is not wrapped (as Box2D's angle), its cosine and sine are
/// carried along.
struct DriveState {
  double x{0.0};      ///< [m]
  double y{0.0};      ///< [m]
  double theta{0.0};  ///< [rad]
  double v{0.0};      ///< forward speed [m/s]
  double w{0.0};      ///< turn rate [rad/s]
  double c{1.0};      ///< cos theta
  double s{0.0};      ///< sin theta
};

inline DriveState drive_state(const Pose& p, double v, double w) {
  return {p.x, p.y, p.theta, v, w, std::cos(p.theta), std::sin(p.theta)};
}

/// One step of length dt toward `target` (within limits), from st.
inline void drive_step(DriveState& st, const Twist& target, const Limits& lim, double dt) {
  st.v += std::clamp(target.v - st.v, -lim.a * dt, lim.a * dt);
  st.w += std::clamp(target.w - st.w, -lim.alpha * dt, lim.alpha * dt);
  st.x += dt * st.v * st.c;
  st.y += dt * st.v * st.s;
  const double d = dt * st.w;
  if (d == 0.0) return;
  st.theta += d;
  if (std::abs(d) > 0.05) {
    st.c = std::cos(st.theta);
    st.s = std::sin(st.theta);
    return;
  }
  // Rotate (c, s) by the small turn d: its cosine and sine by their Taylor series, exact to
  // double precision for |d| <= 0.05 rad (a physics step turns 0.008 rad at pi/4 rad/s).
  const double d2 = d * d;
  const double cd = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0));
  const double sd = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0)));
  const double c = st.c * cd - st.s * sd;
  st.s = st.s * cd + st.c * sd;
  st.c = c;
}

}  // namespace ramp::planner
