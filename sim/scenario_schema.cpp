#include "sim/scenario_schema.hpp"

#include <algorithm>

#include "planner/planner_params.hpp"

namespace ramp::sim::schema {
namespace {

using Keys = std::vector<std::string>;

Keys planner_keys() {
  Keys k{"mode"};
  planner::PlannerParams p;
  planner::for_each_param(p, [&](const planner::ParamInfo& info, auto&) { k.emplace_back(info.key); });
  return k;
}

}  // namespace

const std::vector<std::string>& keys(Ctx c) {
  static const Keys root{"name", "description", "seed", "duration", "world", "robot", "obstacles", "planner", "sim",
                         "bridge"};
  static const Keys world{"size", "walls", "margin"};
  static const Keys robot{"shape", "start", "goal", "goal_tolerance", "limits", "wheel_base", "motion_error"};
  static const Keys limits{"v", "w", "a", "alpha", "min_radius"};
  static const Keys motion_error{"wheel_bias", "wheel_noise", "period", "odometry"};
  static const Keys obstacle{"name", "shape", "start", "static", "limits", "script", "repeat"};
  static const Keys planner = planner_keys();
  static const Keys sim{"physics_hz", "stop_on_collision"};
  static const Keys bridge{"node", "cmd_vel", "odom", "obstacle_odom", "command_hz", "stale_timeout",
                           "startup_timeout", "odom_origin", "use_stamps", "sim_odom_hz", "sim_command_timeout",
                           "cmd_type", "odom_qos"};
  static const Keys shape{"octagon", "circle", "box", "polygon"};
  static const Keys step{"wait", "straight", "turn", "arc", "s_motion", "goto", "stop"};
  static const Keys straight{"speed", "time"};
  static const Keys turn{"rate", "time"};
  static const Keys arc{"speed", "rate", "time"};
  static const Keys s_motion{"speed", "rate", "switch", "time"};
  static const Keys go_to{"points", "speed"};
  static const Keys none;
  switch (c) {
    case Ctx::root: return root;
    case Ctx::world: return world;
    case Ctx::robot: return robot;
    case Ctx::limits: return limits;
    case Ctx::motion_error: return motion_error;
    case Ctx::obstacle: return obstacle;
    case Ctx::planner: return planner;
    case Ctx::sim: return sim;
    case Ctx::bridge: return bridge;
    case Ctx::shape: return shape;
    case Ctx::step: return step;
    case Ctx::straight: return straight;
    case Ctx::turn: return turn;
    case Ctx::arc: return arc;
    case Ctx::s_motion: return s_motion;
    case Ctx::go_to: return go_to;
    case Ctx::names:
    case Ctx::obstacles:
    case Ctx::script:
    case Ctx::list:
    case Ctx::value: return none;
  }
  return none;
}

bool is_map(Ctx c) { return !keys(c).empty() || open_map(c); }

bool open_map(Ctx c) { return c == Ctx::names; }

bool is_list(Ctx c) { return c == Ctx::obstacles || c == Ctx::script || c == Ctx::list; }

Ctx child(Ctx c, const std::string& key) {
  switch (c) {
    case Ctx::root:
      if (key == "world") return Ctx::world;
      if (key == "robot") return Ctx::robot;
      if (key == "obstacles") return Ctx::obstacles;
      if (key == "planner") return Ctx::planner;
      if (key == "sim") return Ctx::sim;
      if (key == "bridge") return Ctx::bridge;
      return Ctx::value;
    case Ctx::world: return key == "size" ? Ctx::list : Ctx::value;
    case Ctx::robot:
      if (key == "shape") return Ctx::shape;
      if (key == "limits") return Ctx::limits;
      if (key == "motion_error") return Ctx::motion_error;
      if (key == "start" || key == "goal") return Ctx::list;
      return Ctx::value;
    case Ctx::motion_error: return key == "wheel_bias" || key == "odometry" ? Ctx::list : Ctx::value;
    case Ctx::obstacle:
      if (key == "shape") return Ctx::shape;
      if (key == "limits") return Ctx::limits;
      if (key == "script") return Ctx::script;
      if (key == "start") return Ctx::list;
      return Ctx::value;
    case Ctx::shape: return key == "box" || key == "polygon" ? Ctx::list : Ctx::value;
    case Ctx::step:
      if (key == "straight") return Ctx::straight;
      if (key == "turn") return Ctx::turn;
      if (key == "arc") return Ctx::arc;
      if (key == "s_motion") return Ctx::s_motion;
      if (key == "goto") return Ctx::go_to;
      return Ctx::value;
    case Ctx::s_motion: return key == "time" ? Ctx::value : Ctx::list;
    case Ctx::go_to: return key == "points" ? Ctx::list : Ctx::value;
    case Ctx::bridge: return key == "obstacle_odom" ? Ctx::names : Ctx::value;
    default: return Ctx::value;
  }
}

Ctx item(Ctx c) {
  if (c == Ctx::obstacles) return Ctx::obstacle;
  if (c == Ctx::script) return Ctx::step;
  if (c == Ctx::list) return Ctx::list;
  return Ctx::value;
}

namespace {

/// Levenshtein distance of two short strings.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string unknown_key(const std::string& key, const std::string& where, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_d = 0;
  if (key.size() <= 64) {  // long keys are not typos, and not worth the time
    const std::size_t limit = std::max<std::size_t>(1, key.size() / 3);
    for (const auto& k : allowed) {
      const std::size_t d = distance(key, k);
      if (d <= limit && (best.empty() || d < best_d)) best = k, best_d = d;
    }
  }
  return "unknown key '" + key + "' in " + where + " (" + (best.empty() ? "" : "did you mean '" + best + "'? ") +
         "allowed: " + join(allowed) + ")";
}

std::string join(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

}  // namespace ramp::sim::schema
