#pragma once
// `dwa`: the dynamic window approach (Fox, Burgard and Thrun 1997) behind the planner
// interface, as a baseline. Each planning cycle it
//   1. takes the dynamic window: the (v, w) reachable from the current velocity within one
//      period (the time since the last choice, at least DwaParams::control_period) at the
//      acceleration limits, within the speed limits (planner/dwa/dynamic_window.hpp);
//   2. samples it on a v_samples x w_samples grid and rolls each pair out as an arc over the
//      horizon against the obstacles' predictions (planner/prediction.hpp), checked as RAMP-H
//      checks (planner/collision_checker.hpp: footprints, safety margin and its growth, the
//      world's edge and walls);
//   3. keeps the admissible pairs (the robot can still brake before the first predicted
//      collision on the arc; and stop at the goal) and takes the one of largest
//      G = sigma(alpha heading + beta dist + gamma velocity) (planner/dwa/objective.hpp);
//   4. with none admissible, turns in place toward the heading target if that arc is clear,
//      else brakes at full deceleration.
// The heading is measured, at the pose reached after heading_time and full braking, to the goal
// or (global_path) to the farthest point in sight on an NF1 path around the obstacles that stand
// (planner/dwa/navigation_function.hpp, the global dynamic window approach's remedy for local
// minima). The choice is made in plan(); command() returns it; there are no control cycles to
// schedule (next_control_time() is +inf), and each choice counts as a control cycle.

#include <cstdint>
#include <vector>

#include "planner/collision_checker.hpp"
#include "planner/dwa/dynamic_window.hpp"
#include "planner/dwa/navigation_function.hpp"
#include "planner/dwa/objective.hpp"
#include "planner/planner.hpp"

namespace ramp::planner {

class DwaPlanner final : public Planner {
 public:
  DwaPlanner(const PlannerParams& params, const RobotModel& robot, const Task& task);
  DwaPlanner(const DwaPlanner&) = delete;  // query_ points into robot_
  DwaPlanner& operator=(const DwaPlanner&) = delete;

  Status start(double t, const BodyState& odometry) override;
  Status sense(double t, const std::vector<ObstacleObservation>& obstacles) override;
  Status plan(double t, const BodyState& odometry) override;
  Status control(double t, const BodyState& odometry) override;
  double next_control_time() const override;
  Twist command(double t, const BodyState& odometry) override;
  bool goal_reached() const override { return at_goal_; }
  const PlannerStats& stats() const override { return stats_; }
  void snapshot(Snapshot& out) const override;
  void report(std::vector<ReportField>& out) const override;
  /// following its choice, turning (in place), paused (braking with nothing admissible) or at
  /// the goal; judged clear when no collision was predicted on the chosen rollout.
  ActivityReport activity(double t) const override;

  /// The velocity chosen by the latest planning cycle.
  Twist chosen() const { return chosen_; }
  /// The window of the latest planning cycle.
  const VelocityWindow& window() const { return window_; }
  /// The sampled window of the latest planning cycle with its terms: index i * w_samples + j.
  const std::vector<WindowCandidate>& candidates() const { return grid_; }
  /// Where the latest planning cycle measured the heading to [m].
  const Vec2& heading_target() const { return target_; }

 private:
  void choose(double t);
  void update_navigation();
  /// Steps of rollout_dt in every rollout (over the horizon).
  int steps() const;
  /// Rolls c out from the robot's pose at t into rollout_ and checks it.
  CollisionResult check(double t, const Twist& c);
  /// Smallest distance of rollout_'s centres after the first to the edge of where the centre may
  /// be [m].
  double edge_gap() const;
  /// rollout_ enters the goal region by t_until [s].
  bool reaches_goal(double t_until) const;
  void view(const Twist& c, std::uint64_t id, TrajectoryView& out) const;

  DwaParams p_;
  PredictionParams prediction_;
  CollisionParams collision_;
  RobotModel robot_;
  Task task_;
  CollisionQuery query_;
  PlannerStats stats_;

  bool started_{false};
  bool at_goal_{false};
  double t_{0.0};             ///< time of the latest call [s]
  BodyState odom_;            ///< odometry of the latest planning cycle
  std::vector<PredictedObstacle> obstacles_;

  // navigation function around the obstacles that stand
  NavigationFunction nav_;
  std::vector<StandingObstacle> standing_;  ///< those it was built for
  bool nav_stale_{true};
  Vec2 nav_lo_{0.0, 0.0}, nav_hi_{0.0, 0.0};  ///< its grid's extent [m]

  // the latest choice
  Twist chosen_;
  double t_choice_{-1.0};     ///< [s]; < 0 before the first
  Pose origin_;               ///< the pose its rollouts started from
  VelocityWindow window_;
  Vec2 target_{0.0, 0.0};
  int nv_{0}, nw_{0};
  int best_{-1};              ///< index into grid_, -1 when the fallback chose
  bool chosen_clear_{false};  ///< no collision predicted on the chosen rollout
  std::vector<WindowCandidate> grid_;
  std::vector<double> scratch_;
  std::vector<TrajectoryState> rollout_;
  std::vector<double> times_;  ///< of every rollout [s]
  PredictedPoses poses_;       ///< the obstacles' at times_

  // figures for report()
  std::int64_t fallback_cycles_{0};   ///< cycles with no admissible pair
  std::int64_t navigation_builds_{0};
};

}  // namespace ramp::planner
