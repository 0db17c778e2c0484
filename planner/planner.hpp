#pragma once
// The interface every planner implements and every executive drives: the lockstep executive
// (sim/executive.hpp), `ramp run --realtime`, `ramp bridge` and `ramp sim-ros`'s pair. A
// planner never reads a clock, never sleeps and never starts a thread; each call takes the
// time t it runs at.
//   start(t, odometry)    begin from the robot's odometry
//   sense(t, obstacles)   sensing cycle: the obstacles' latest states
//   plan(t, odometry)     planning cycle
//   control(t, odometry)  control cycle, due at next_control_time()
//   command(t, odometry)  the velocity command for the base now
// The simulator's executive calls it in lockstep; the bridge from wall-clock threads
// (serialised by the caller). Planners are made by name through planner/registry.hpp.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "planner/planner_params.hpp"
#include "planner/types.hpp"

namespace ramp::planner {

/// The base the planner drives.
struct RobotModel {
  Footprint footprint;    ///< body frame
  Limits limits;
  double wheel_base{0.23};  ///< [m]
};

/// Where the robot may plan and where it must go.
struct Task {
  Vec2 region{3.5, 3.5};        ///< planning region [0,w]x[0,h] [m]
  Vec2 goal{3.5, 3.5};          ///< [m]
  bool has_goal_theta{false};   ///< goal heading is a soft preference when set
  double goal_theta{0.0};       ///< [rad]
  double goal_tolerance{0.2};   ///< goal reached within this distance of the centre [m]
  /// Free space around the region the robot may use (the world's margin; 0 inside walls): a
  /// trajectory on which the robot's footprint leaves it collides with the world's edge [m].
  double region_margin{std::numeric_limits<double>::infinity()};
};

/// Where a planner keeps the robot's centre: the footprint's radius, the safety margin and the
/// edge clearance inside the free space around the region; inside walls, that far from them.
/// (An obstacle's centre_box is the edges less its inner radius: where it can be, not where it
/// is kept.)
inline CentreBox centre_bounds(const Task& t, double radius, double margin, double edge_clearance) {
  const double m = t.region_margin - radius - margin - edge_clearance;
  return {Vec2(-m, -m), t.region + Vec2(m, m)};
}

/// One obstacle as the robot receives it from the obstacle's own broadcast.
struct ObstacleObservation {
  int id{0};            ///< stable index of the obstacle
  BodyState state;      ///< pose and body-frame velocities at state.t
  Footprint footprint;  ///< body frame
};

/// The prediction every planner makes of an observed obstacle: with p.edges, its centre kept
/// inside the world's edges of `task`.
inline Prediction predict(const ObstacleObservation& o, const PredictionParams& p, const Task& task) {
  return Prediction(o.state, p, centre_box(task.region, task.region_margin, o.footprint));
}

enum class Status {
  ok,
  paused,         ///< moving is unsafe: imminent collision on the executing segment
  goal_reached,
  no_trajectory,  ///< nothing to execute (e.g. before start())
  invalid_input,  ///< non-finite or out-of-order input; nothing changed
};

const char* to_string(Status s);

/// Counters and cycle lengths, for summary.json.
struct PlannerStats {
  std::int64_t planning_cycles{0};
  std::int64_t control_cycles{0};
  std::int64_t sensing_cycles{0};
  std::int64_t trajectory_switches{0};
  std::vector<double> control_cycle_lengths;  ///< sim-time length of each completed control cycle [s]
};

/// What a planner is doing at a moment: the failure analysis of summary.json (`first_contact`).
enum class Activity {
  none,         ///< nothing to follow (not started, or no trajectory)
  following,    ///< driving along its trajectory (a reactive planner: its chosen command)
  turning,      ///< turning in place on its trajectory
  paused,       ///< stopped for an imminent collision
  backing_off,  ///< backing away while paused
  at_goal,      ///< stopped where it believes the goal is
};
const char* to_string(Activity a);

struct ActivityReport {
  Activity activity{Activity::none};
  /// What it follows was predicted collision-free at its last check (a sensing cycle).
  bool judged_clear{false};
};

/// A planner's own figure for summary.json (e.g. the oracle's search status): a number or a text.
struct ReportField {
  std::string key;
  double number{0.0};
  std::string text;
  bool is_text{false};
};

/// A trajectory as drawn: sampled centres, where its non-holonomic part ends, its knots.
struct TrajectoryView {
  std::vector<Vec2> points;     ///< sampled positions along the trajectory [m]
  int nonholonomic_end{0};      ///< points[0, nonholonomic_end) are the Bezier/transition part
  std::vector<Vec2> knots;      ///< knot configurations of the holonomic path [m]
  bool feasible{true};
  double cost{0.0};
  std::uint64_t id{0};          ///< stable identity while the trajectory lives
};

/// The planner's state at one time, for the recorder and the renderer.
struct Snapshot {
  double t{0.0};
  std::vector<TrajectoryView> population;
  int best{-1};                                  ///< index into population, -1 if none
  TrajectoryView executing;                      ///< what the robot is following
  std::vector<std::vector<Vec2>> predictions;    ///< per observed obstacle: predicted centres
  bool paused{false};
};

class Planner {
 public:
  virtual ~Planner() = default;

  /// Begin at time t from the robot's odometry.
  virtual Status start(double t, const BodyState& odometry) = 0;
  /// Sensing cycle.
  virtual Status sense(double t, const std::vector<ObstacleObservation>& obstacles) = 0;
  /// Planning cycle.
  virtual Status plan(double t, const BodyState& odometry) = 0;
  /// Control cycle, called at the first step at or after next_control_time().
  virtual Status control(double t, const BodyState& odometry) = 0;
  /// Time at which control() is next due; +inf when none is scheduled.
  virtual double next_control_time() const = 0;
  /// Velocity command for the base at time t (zero while paused or at the goal).
  virtual Twist command(double t, const BodyState& odometry) = 0;

  /// Stopped because moving on is unsafe (imminent collision).
  virtual bool paused() const { return false; }
  /// The planner believes, from odometry, that the robot is at the goal.
  virtual bool goal_reached() const = 0;
  virtual const PlannerStats& stats() const = 0;
  /// Fill `out` with what to draw (allocates; off the hot path).
  virtual void snapshot(Snapshot& out) const = 0;
  /// The planner's own figures for summary.json, appended to `out`.
  virtual void report(std::vector<ReportField>& /*out*/) const {}
  /// What it is doing at time t (the time of the latest command()).
  virtual ActivityReport activity(double /*t*/) const { return {}; }
};

}  // namespace ramp::planner
