#pragma once
// An obstacle's scripted motion: the scenario's steps turned into a commanded (v, w) at
// every physics step. The body's drive then reaches the command within its own limits.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planner/rng.hpp"
#include "planner/types.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

class ObstacleScript {
 public:
  /// `index` is the obstacle's position in the scenario's list: S-motion legs are drawn from
  /// the stream (seed, index), so the same seed gives the same motion.
  ObstacleScript(const ObstacleSpec& spec, std::uint64_t seed, std::size_t index);

  /// Command at sim time t (called once per physics step with increasing t), from the
  /// obstacle's ground-truth pose (used by `goto`).
  Twist command(double t, const Pose& pose);

  /// Index of the step running at the last command() call; script().size() once finished.
  std::size_t current_step() const { return step_; }
  bool finished() const { return done_; }

 private:
  void enter_step(double t);
  void draw_leg(double t);

  std::vector<ScriptStep> steps_;
  bool repeat_{false};
  Limits limits_;
  Rng rng_;
  std::size_t step_{0};
  double step_start_{0.0};   ///< [s]
  bool entered_{false};
  bool done_{false};
  // s_motion: the current leg
  double leg_end_{0.0};      ///< [s]
  double leg_speed_{0.0};    ///< [m/s]
  double leg_rate_{0.0};     ///< signed [rad/s]
  int leg_sign_{1};
  // goto: index of the next waypoint
  std::size_t waypoint_{0};
};

}  // namespace ramp::sim
