#pragma once
// Trajectory tracking for a differential drive (Kanayama et al. 1990): feedforward (v_r, w_r)
// from the reference plus feedback on the pose error (e_x, e_y, e_th) in the robot frame,
//   v = v_r cos e_th + Kx e_x
//   w = w_r + v_r (Ky e_y + Kth sin e_th)
// then both saturated together so the commanded curvature is kept.

#include "planner/types.hpp"

namespace ramp::planner {

struct TrackingParams {
  double kx{1.5};    ///< along-track gain [1/s]
  double ky{8.0};    ///< cross-track gain [rad/m^2]
  double kth{3.0};   ///< heading gain [1/m]
  double kw_rest{2.0};  ///< heading gain when the reference stands (rotation in place) [1/s]
  /// Hybrid: once the robot has driven at w_max R, off a standing reference never turn tighter
  /// than the turning radius (keep_turning_radius below); false: the command as tracking gives
  /// it [-]
  bool keep_radius{false};
};

struct TrackingReference {
  Pose pose;
  double v{0.0};  ///< [m/s]
  double w{0.0};  ///< [rad/s]
};

/// Command for a base at `odom` to follow `ref`, within `limits` (curvature kept).
Twist track(const TrackingReference& ref, const Pose& odom, const Limits& limits, const TrackingParams& params);

/// No turn in place while a base follows a moving reference: the turn rate commanded within
/// |now.v| / R (R = limits.min_radius), and a base still turning tighter than that
/// (|now.w| R > |now.v|, its turn rate winding down at alpha) held at the speed |now.w| R along
/// the way it moves. Without it a base that slows to rest, or reverses, with some turn rate left
/// (w changes at alpha, v at a) turns briefly in place.
Twist keep_turning_radius(const Twist& cmd, const Twist& now, const Limits& limits);

}  // namespace ramp::planner
