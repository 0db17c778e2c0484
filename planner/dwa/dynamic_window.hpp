#pragma once
// The search space of the dynamic window approach (Fox, Burgard and Thrun 1997, Sec. 3.2):
//   Vs  the velocities within the robot's limits (forward speeds from v_min);
//   Vd  those reachable from the current (v, w) within one period at the accelerations' limits;
//   Va  the admissible ones: the robot can still stop before the closest collision on the arc,
//       v <= sqrt(2 dist(v, w) a) and |w| <= sqrt(2 angle(v, w) alpha).
// dynamic_window() is Vs ∩ Vd, a rectangle in (v, w); admissible() is the test of Va.

#include "planner/types.hpp"

namespace ramp::planner {

/// A rectangle of velocities: v in [v_lo, v_hi] [m/s], w in [w_lo, w_hi] [rad/s].
struct VelocityWindow {
  double v_lo{0.0}, v_hi{0.0};  ///< [m/s]
  double w_lo{0.0}, w_hi{0.0};  ///< [rad/s]
};

/// Vs ∩ Vd from the current velocity `now`, over `period` [s], with forward speeds from v_min
/// [m/s] (at least -limits.v). A current velocity outside Vs gives the edge of Vs nearest to it
/// (never an empty window).
VelocityWindow dynamic_window(const Twist& now, const Limits& limits, double v_min, double period);

/// Va: from (v, w) the robot can brake to rest within `dist` [m] of travel and `angle` [rad] of
/// turning at the limits' accelerations (+inf: nothing on the arc).
bool admissible(const Twist& c, double dist, double angle, const Limits& limits);

}  // namespace ramp::planner
