#pragma once
// The differential drive of a body: a commanded (v, w) becomes left and right wheel speeds,
// the motion error acts on the wheels, and the result is held within the base's limits.
// World applies the acceleration limits and the rolling constraint.

#include "planner/rng.hpp"
#include "planner/types.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

class DiffDrive {
 public:
  DiffDrive(const Limits& limits, double wheel_base, const MotionError& error, Rng rng);

  /// Body velocities the wheels achieve for `cmd` at sim time t (wheel bias and noise applied,
  /// then saturated to the limits).
  Twist achieved(const Twist& cmd, double t);

  const Limits& limits() const { return limits_; }

 private:
  Limits limits_;
  double wheel_base_;
  MotionError error_;
  Rng rng_;
  double next_draw_{0.0};           ///< [s]
  double noise_l_{0.0}, noise_r_{0.0};  ///< relative errors of the wheels
};

}  // namespace ramp::sim
