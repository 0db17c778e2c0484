#pragma once
// The outcome and metrics of one run: the fields of summary.json (../CLI.md). Metrics are
// from ground truth; planner counts from the planner.

#include <cstdint>
#include <optional>
#include <string>

#include <vector>

#include "planner/planner.hpp"
#include "sim/failure_analysis.hpp"
#include "sim/statistics.hpp"

namespace ramp::sim {

struct RunSummary {
  std::string scenario;
  std::uint64_t seed{1};
  std::string mode;
  std::string outcome;                  ///< goal | collision | timeout | fault (sim/outcome.hpp)
  std::string fault;                    ///< what the planner refused, for `fault`; "" otherwise
  std::string failure_cause;            ///< sim::failure_cause() of a run without the goal; "" for a goal
  FirstContact first_contact;           ///< the robot's first contact, if any
  double goal_error{0.0};               ///< distance of the robot's centre from the goal at the end [m] (ground truth)
  std::optional<double> time_to_goal;   ///< [s], set only for `goal`
  double sim_time{0.0};                 ///< sim time the run lasted [s]
  double path_length{0.0};              ///< [m]
  int collisions{0};
  std::string first_collision_with;     ///< name of the body first touched, "" if none
  double min_clearance{0.0};            ///< [m]
  std::int64_t planning_cycles{0};
  std::int64_t control_cycles{0};
  std::int64_t sensing_cycles{0};
  std::int64_t trajectory_switches{0};
  int rotations_in_place{0};
  int rotations_after_start{0};         ///< of those, begun after the robot first drove and not while paused
  /// Where the run's time went (sim/run_metrics.hpp; paused is imminent_collision_time) [s].
  double time_driving{0.0}, time_turning{0.0}, time_curving{0.0}, time_standing{0.0};
  double imminent_collision_time{0.0};  ///< [s]
  Moments planning_cycle_ms;            ///< compute time of one planning cycle [ms]
  double start_ms{0.0};                 ///< compute time of the planner's start() (the oracle's search) [ms]
  Moments control_cycle_s;              ///< sim-time length of control cycles [s]
  double max_speed{0.0};                ///< [m/s]
  double max_angular_speed{0.0};        ///< [rad/s]
  double max_accel{0.0};                ///< [m/s^2]
  double max_angular_accel{0.0};        ///< [rad/s^2]
  double mean_abs_accel{0.0};           ///< smoothness: mean |dv/dt| over the run [m/s^2]
  double turn_per_metre{0.0};           ///< smoothness: total |heading change| / path length [rad/m]
  double max_lateral_speed{0.0};        ///< largest sideways speed away from contacts [m/s]
  std::string trace_hash;               ///< 16 hex digits
  double wall_time{0.0};                ///< [s]
  double realtime_factor{0.0};          ///< sim seconds per wall second
  long physics_steps{0};
  std::vector<planner::ReportField> planner_report;  ///< the planner's own figures (top-level fields)
};

}  // namespace ramp::sim
