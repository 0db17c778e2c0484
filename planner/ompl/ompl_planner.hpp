#pragma once
// `ompl`: a replanning baseline on OMPL (planner/ompl/dubins_search.hpp). From the robot's state
// it plans to the goal with RRTConnect on a Dubins space (turning radius v_max / w_max, forward
// only: a differential drive that should not back up), against the obstacles' predictions
// (planner/prediction.hpp, as RAMP-H), simplifies the path, time-parameterises it with the
// time-optimal profiles and follows it with the tracking controller.
//   sense    new predictions; the followed path is checked against them: a collision within
//            check_horizon asks for a replan, one within brake_time brakes (paused)
//   plan     replans when asked, every replan_period, and at every cycle while braked; a new
//            path is taken when the followed one is worse (collides sooner, or arrives later)
//   control  due when a new path is taken: the switch onto it (a control cycle)
//   command  the tracker on the followed path; zero while braked or at the goal
// Each plan is bounded by RRTConnect iterations in lockstep runs (PlannerSetup::clock empty)
// and by wall time in real-time runs; every random draw is seeded from the run's seed.

#include <cstdint>
#include <functional>
#include <memory>

#include "planner/planner.hpp"

namespace ramp::planner {

class OmplPlanner final : public Planner {
 public:
  OmplPlanner(const PlannerParams& params, const RobotModel& robot, const Task& task, std::uint64_t seed,
              std::function<double()> clock);
  ~OmplPlanner() override;
  OmplPlanner(const OmplPlanner&) = delete;
  OmplPlanner& operator=(const OmplPlanner&) = delete;

  Status start(double t, const BodyState& odometry) override;
  Status sense(double t, const std::vector<ObstacleObservation>& obstacles) override;
  Status plan(double t, const BodyState& odometry) override;
  Status control(double t, const BodyState& odometry) override;
  double next_control_time() const override;
  Twist command(double t, const BodyState& odometry) override;
  bool paused() const override;
  bool goal_reached() const override;
  const PlannerStats& stats() const override;
  ActivityReport activity(double t) const override;
  void snapshot(Snapshot& out) const override;
  void report(std::vector<ReportField>& out) const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ramp::planner
