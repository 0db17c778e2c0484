#include "app/summary_json.hpp"

#include <cmath>

namespace ramp::app {

Json moments_json(const sim::Moments& m, bool full) {
  Json j = Json::object();
  j["mean"] = m.mean;
  j["sd"] = m.sd;
  if (full) {
    j["p50"] = m.p50;
    j["p99"] = m.p99;
    j["max"] = m.max;
  }
  j["n"] = m.n;
  return j;
}

namespace {

void flatten_into(const std::string& prefix, const Json& j,
                  std::vector<std::pair<std::string, Json>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten_into(prefix.empty() ? it.key() : prefix + "." + it.key(), it.value(), out);
  } else {
    out.emplace_back(prefix, j);
  }
}
}  // namespace

Json summary_to_json(const sim::RunSummary& s) {
  Json o;
  o["scenario"] = s.scenario;
  o["seed"] = s.seed;
  o["mode"] = s.mode;
  o["outcome"] = s.outcome;
  o["fault"] = s.fault.empty() ? Json(nullptr) : Json(s.fault);
  o["failure_cause"] = s.failure_cause.empty() ? Json(nullptr) : Json(s.failure_cause);
  o["goal_error"] = s.goal_error;
  {
    const sim::FirstContact& c = s.first_contact;
    const auto num = [&](double v) { return c.happened && std::isfinite(v) ? Json(v) : Json(nullptr); };
    o["first_contact"] = {{"t", num(c.t)},
                          {"with", c.happened ? Json(c.with) : Json(nullptr)},
                          {"robot_v", num(c.robot_v)},
                          {"robot_w", num(c.robot_w)},
                          {"obstacle_v", num(c.obstacle_v)},
                          {"obstacle_w", num(c.obstacle_w)},
                          {"activity", c.happened ? Json(c.activity) : Json(nullptr)},
                          {"judged_clear", c.happened ? Json(c.judged_clear) : Json(nullptr)},
                          {"prediction_error", num(c.prediction_error)},
                          {"prediction_age", num(c.prediction_age)}};
  }
  o["time_to_goal"] = s.time_to_goal ? Json(*s.time_to_goal) : Json(nullptr);
  o["path_length"] = s.path_length;
  o["collisions"] = s.collisions;
  o["first_collision_with"] = s.first_collision_with;
  o["min_clearance"] = s.min_clearance;
  o["planning_cycles"] = s.planning_cycles;
  o["control_cycles"] = s.control_cycles;
  o["sensing_cycles"] = s.sensing_cycles;
  o["trajectory_switches"] = s.trajectory_switches;
  o["rotations_in_place"] = s.rotations_in_place;
  o["rotations_after_start"] = s.rotations_after_start;
  o["time_split"] = {{"driving", s.time_driving},
                     {"slowed_for_curves", s.time_curving},
                     {"turning_in_place", s.time_turning},
                     {"paused", s.imminent_collision_time},
                     {"standing", s.time_standing}};
  o["imminent_collision_time"] = s.imminent_collision_time;
  o["planning_cycle_ms"] = moments_json(s.planning_cycle_ms, true);
  o["start_ms"] = s.start_ms;
  o["control_cycle_s"] = moments_json(s.control_cycle_s, false);
  o["max_speed"] = s.max_speed;
  o["max_angular_speed"] = s.max_angular_speed;
  o["max_accel"] = s.max_accel;
  o["max_angular_accel"] = s.max_angular_accel;
  o["max_lateral_speed"] = s.max_lateral_speed;
  o["mean_abs_accel"] = s.mean_abs_accel;
  o["turn_per_metre"] = s.turn_per_metre;
  o["sim_time"] = s.sim_time;
  o["physics_steps"] = s.physics_steps;
  o["trace_hash"] = s.trace_hash;
  o["wall_time"] = s.wall_time;
  o["realtime_factor"] = s.realtime_factor;
  for (const planner::ReportField& f : s.planner_report) o[f.key] = f.is_text ? Json(f.text) : Json(f.number);
  return o;
}

std::vector<std::pair<std::string, Json>> flatten(const Json& j) {
  std::vector<std::pair<std::string, Json>> out;
  flatten_into("", j, out);
  return out;
}

}  // namespace ramp::app
