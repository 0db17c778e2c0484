#include "planner/oracle/oracle_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planner/input_checks.hpp"
#include "planner/tracking_controller.hpp"

namespace ramp::planner {

OraclePlanner::OraclePlanner(const PlannerParams& params, const RobotModel& robot, const Task& task,
                             std::shared_ptr<const ObstacleFuture> future)
    : params_(params), robot_(robot), task_(task), future_(std::move(future)) {}

Status OraclePlanner::start(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  BodyState s = odometry;
  s.t = t;
  result_ = oracle_search(*future_, robot_, task_, s, params_.oracle);
  started_ = true;
  t0_ = t_ = t;
  return result_.status == OracleStatus::found ? Status::ok : Status::no_trajectory;
}

Status OraclePlanner::sense(double t, const std::vector<ObstacleObservation>& obstacles) {
  if (!std::isfinite(t) || !finite(obstacles)) return Status::invalid_input;
  ++stats_.sensing_cycles;
  t_ = t;
  return Status::ok;
}

Status OraclePlanner::plan(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  if (!started_) return Status::no_trajectory;
  ++stats_.planning_cycles;
  t_ = t;
  if (at_goal_) return Status::goal_reached;
  return result_.status == OracleStatus::found ? Status::ok : Status::no_trajectory;
}

Status OraclePlanner::control(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  return started_ ? Status::ok : Status::no_trajectory;
}

double OraclePlanner::next_control_time() const { return std::numeric_limits<double>::infinity(); }

Twist OraclePlanner::command(double t, const BodyState& odometry) {
  if (!started_ || !finite(odometry)) return {};
  t_ = t;
  if (near_goal(odometry, task_)) at_goal_ = true;
  if (at_goal_ || result_.status != OracleStatus::found) return {};
  // The reference: the plan's pose at this step and the speeds it takes over the step.
  const auto& states = result_.states;
  const long last = static_cast<long>(states.size()) - 1;
  const long k = std::clamp<long>(std::lround((t - t0_) / future_->dt), 0, last);
  const DriveState& at = states[k];
  const DriveState& next = states[std::min(k + 1, last)];
  TrackingReference ref;
  ref.pose = {at.x, at.y, at.theta};
  ref.v = next.v;
  ref.w = next.w;
  return track(ref, odometry.pose, robot_.limits, params_.tracking);
}

void OraclePlanner::snapshot(Snapshot& out) const {
  out = Snapshot{};
  out.t = t_;
  if (result_.status != OracleStatus::found) return;
  // The plan to the goal, one point every 0.1 s.
  const int every = std::max(1, static_cast<int>(std::lround(0.1 / future_->dt)));
  for (int k = 0; k <= result_.goal_step; k += every)
    out.executing.points.emplace_back(result_.states[k].x, result_.states[k].y);
  const DriveState& g = result_.states[result_.goal_step];
  out.executing.points.emplace_back(g.x, g.y);
  out.executing.nonholonomic_end = static_cast<int>(out.executing.points.size());
  out.executing.cost = result_.time_to_goal;
}

void OraclePlanner::report(std::vector<ReportField>& out) const {
  const bool found = result_.status == OracleStatus::found;
  out.push_back({"oracle_status", 0.0, to_string(result_.status), true});
  out.push_back({"oracle_nodes_expanded", static_cast<double>(result_.expanded), "", false});
  out.push_back({"oracle_nodes_generated", static_cast<double>(result_.generated), "", false});
  out.push_back({"oracle_planned_time", found ? result_.time_to_goal : std::numeric_limits<double>::quiet_NaN(), "",
                 false});
}

}  // namespace ramp::planner
