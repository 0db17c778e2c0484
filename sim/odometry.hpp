#pragma once
// Wheel odometry of the robot: what the planner sees of its own motion. With zero error
// growth it equals ground truth; otherwise it integrates noisy encoder increments, so its
// heading error turns into a growing position error, and sideways pushes go unseen.

#include <array>

#include "planner/rng.hpp"
#include "planner/types.hpp"

namespace ramp::sim {

class Odometry {
 public:
  /// growth: std dev of distance error per metre travelled [m/m], of heading error per
  /// radian turned [rad/rad]; both enter as random walks (variance per metre / per radian).
  Odometry(const Pose& start, const std::array<double, 2>& growth, Rng rng);

  /// Advance by one physics step of length dt ending at time t, from the ground-truth poses
  /// before and after it and the ground-truth body velocities after it.
  void update(const Pose& before, const Pose& after, double v, double w, double t, double dt);

  /// A kidnapped-robot step: from now on the odometry is off by `by` (x, y in the world frame,
  /// heading): its pose jumps by as much, and the motion it integrates afterwards is turned by
  /// by.theta, as if its frame had moved. Jumps add up.
  void jump(const Pose& by);

  const BodyState& state() const { return state_; }

 private:
  std::array<double, 2> growth_;
  Rng rng_;
  BodyState state_;
  Pose truth_;  ///< the ground truth of the last update
  // Exact odometry after a jump: odometry = pivot + shift + R(turn) (truth - pivot).
  bool jumped_{false};
  Vec2 pivot_{0.0, 0.0}, shift_{0.0, 0.0};
  double turn_{0.0};
};

}  // namespace ramp::sim
