#pragma once
// Ground-truth metrics of the robot accumulated step by step: the measured fields of
// summary.json (../CLI.md). Shared by the lockstep executive and `ramp sim-ros`.

#include <limits>

#include "sim/run_summary.hpp"
#include "sim/world.hpp"

namespace ramp::sim {

struct RunMetrics {
  static constexpr double kTurnInPlaceW = 0.1;   ///< |w| above this ... [rad/s]
  static constexpr double kTurnInPlaceV = 0.01;  ///< ... while |v| below this is a rotation in place [m/s]

  double path_length{0.0};                                       ///< [m]
  double min_clearance{std::numeric_limits<double>::infinity()};  ///< [m]
  double max_speed{0.0}, max_w{0.0}, max_accel{0.0}, max_alpha{0.0}, max_lateral{0.0};
  double sum_abs_accel{0.0}, turned{0.0};
  long accel_samples{0};
  int rotations{0};
  int rotations_after_start{0};  ///< begun after the robot first drove, while not paused
  bool rotating{false};
  bool has_driven{false};        ///< |v| reached kTurnInPlaceV once
  /// Where the time went [s]: paused (for imminent collision, backing off included); turning in
  /// place; slowed for a curve (turning while slower than kSlowFraction of v_max); driving (the
  /// rest of the moving time); standing (at rest, not paused).
  double paused_time{0.0}, time_driving{0.0}, time_turning{0.0}, time_curving{0.0}, time_standing{0.0};
  double v_max{0.33};  ///< the robot's speed limit [m/s]
  static constexpr double kSlowFraction = 0.9;

  /// One physics step of length dt [s] from `prev` to `now`; `touching`: the robot is in contact
  /// (its sideways speed is then not counted); `paused`: the planner paused for imminent collision.
  void add(const BodyKinematics& prev, const BodyKinematics& now, double dt, bool touching, bool paused);

  /// Fill the metric fields of a summary (path, clearance, extremes, smoothness, rotations, pause time).
  void to_summary(RunSummary& s) const;
};

}  // namespace ramp::sim
