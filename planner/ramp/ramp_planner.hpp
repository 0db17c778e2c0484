#pragma once
// RAMP-H (the paper, Sec. III, Algorithm 1) behind the planner interface: a population of
// hybrid trajectories (a quadratic Bezier curve, then straight segments) evolved by genetic
// operators, with sensing, planning and control cycles; or, as the paper's Table I baseline,
// the same cycles on straight segments with stop-and-rotate at the knots (holonomic).

#include <cstdint>
#include <memory>

#include "planner/planner.hpp"

namespace ramp::planner {

class RampPlanner final : public Planner {
 public:
  /// hybrid: RAMP-H; false: the holonomic baseline.
  RampPlanner(const PlannerParams& params, const RobotModel& robot, const Task& task, std::uint64_t seed,
              bool hybrid);
  ~RampPlanner() override;
  RampPlanner(const RampPlanner&) = delete;
  RampPlanner& operator=(const RampPlanner&) = delete;

  Status start(double t, const BodyState& odometry) override;
  Status sense(double t, const std::vector<ObstacleObservation>& obstacles) override;
  Status plan(double t, const BodyState& odometry) override;
  Status control(double t, const BodyState& odometry) override;
  double next_control_time() const override;
  Twist command(double t, const BodyState& odometry) override;
  bool paused() const override;
  bool goal_reached() const override;
  const PlannerStats& stats() const override;
  void snapshot(Snapshot& out) const override;
  ActivityReport activity(double t) const override;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ramp::planner
