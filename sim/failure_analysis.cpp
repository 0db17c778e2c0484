#include "sim/failure_analysis.hpp"

#include <cmath>

namespace ramp::sim {

FirstContact analyse_contact(const Contact& c, const std::vector<BodyKinematics>& before,
                             const std::vector<BodyKinematics>& after, const planner::ActivityReport& activity,
                             const std::vector<planner::ObstacleObservation>& last_sensed,
                             const planner::PredictionParams& prediction, const planner::Task& task) {
  FirstContact f;
  f.happened = true;
  f.t = c.t;
  f.with = c.name;
  f.robot_v = before[0].v;
  f.robot_w = before[0].w;
  f.activity = planner::to_string(activity.activity);
  f.judged_clear = activity.judged_clear;
  if (c.other < 1 || c.other >= static_cast<int>(before.size())) return f;  // a boundary
  f.obstacle_v = before[c.other].v;
  f.obstacle_w = before[c.other].w;
  for (const planner::ObstacleObservation& o : last_sensed) {
    if (o.id != c.other - 1) continue;
    const Pose p = planner::predict(o, prediction, task).at(c.t);
    const Pose& truth = after[c.other].pose;
    f.prediction_error = std::hypot(p.x - truth.x, p.y - truth.y);
    f.prediction_age = c.t - o.state.t;
  }
  return f;
}

std::string failure_cause(const std::string& outcome, const FirstContact& c) {
  if (outcome == "goal") return "";
  if (!c.happened) return outcome;
  if (c.with == "wall" || c.with == "edge") return "wall";
  if (c.activity == "backing_off") return "hit_backing_off";
  if (std::abs(c.robot_v) < 0.02 && std::abs(c.robot_w) < 0.1) return "hit_at_rest";
  if (c.activity == "turning_in_place") return "hit_turning";
  if (!c.judged_clear) return "known_danger";
  return std::isfinite(c.prediction_error) && c.prediction_error > kMispredicted ? "mispredicted" : "judged_clear";
}

const std::vector<std::string>& failure_causes() {
  static const std::vector<std::string> c{"mispredicted", "judged_clear", "known_danger", "hit_at_rest",
                                          "hit_turning",  "hit_backing_off", "wall", "timeout", "stopped_short",
                                          "fault"};
  return c;
}

}  // namespace ramp::sim
