#pragma once
// `oracle`: the clairvoyant bound. It is given the exact future of every obstacle
// (PlannerSetup::future, recorded from the scenario's world without the robot) and searches,
// once in start(), for the minimum-time collision-free motion to the goal
// (planner/oracle/oracle_search.hpp); the robot then follows that plan, one reference state per
// physics step, with the tracking controller. When the search finds nothing (status none or
// budget) the robot holds still. A reference for planners, not a planner: no real robot knows
// the future.

#include <memory>

#include "planner/oracle/obstacle_future.hpp"
#include "planner/oracle/oracle_search.hpp"
#include "planner/planner.hpp"

namespace ramp::planner {

class OraclePlanner final : public Planner {
 public:
  OraclePlanner(const PlannerParams& params, const RobotModel& robot, const Task& task,
                std::shared_ptr<const ObstacleFuture> future);

  Status start(double t, const BodyState& odometry) override;
  Status sense(double t, const std::vector<ObstacleObservation>& obstacles) override;
  Status plan(double t, const BodyState& odometry) override;
  Status control(double t, const BodyState& odometry) override;
  double next_control_time() const override;
  Twist command(double t, const BodyState& odometry) override;
  bool goal_reached() const override { return at_goal_; }
  const PlannerStats& stats() const override { return stats_; }
  void snapshot(Snapshot& out) const override;
  /// oracle_status, oracle_nodes_expanded, oracle_nodes_generated, oracle_planned_time [s].
  void report(std::vector<ReportField>& out) const override;

  const OracleResult& result() const { return result_; }

 private:
  PlannerParams params_;
  RobotModel robot_;
  Task task_;
  std::shared_ptr<const ObstacleFuture> future_;
  PlannerStats stats_;
  OracleResult result_;
  bool started_{false};
  bool at_goal_{false};
  double t0_{0.0};  ///< when the plan starts [s]
  double t_{0.0};   ///< time of the latest call [s]
};

}  // namespace ramp::planner
