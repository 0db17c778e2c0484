#pragma once
// Parameters of the dynamic window approach (planner/dwa/dwa_planner.hpp), read from the `dwa:`
// block under `planner:`. The obstacle predictions and the collision margins are the shared
// ones (planner.prediction_*, planner.safety_margin, margin_growth, exact_footprints,
// edge_clearance), so that DWA and RAMP-H see the same obstacles.

#include <limits>

#include "planner/param_info.hpp"

namespace ramp::planner {

struct DwaParams {
  double control_period{0.05};  ///< shortest time the window's accelerations act over (1/planning_hz) [s]
  double horizon{1.5};          ///< each (v, w) is rolled out this far ahead [s]
  double rollout_dt{0.1};       ///< sample step of a rollout [s]
  int v_samples{7};             ///< speeds sampled across the window
  int w_samples{15};            ///< turn rates sampled across the window
  double v_min{0.0};            ///< slowest forward speed tried (< 0: reversing allowed) [m/s]
  double heading_weight{1.0};   ///< alpha: weight of heading(v, w)
  double clearance_weight{1.25}; ///< beta: weight of dist(v, w)
  double velocity_weight{0.3};  ///< gamma: weight of velocity(v, w)
  double heading_time{0.5};     ///< heading taken at the pose after this long on the arc, then braking [s]
  double dist_cap{1.0};         ///< clearances above this score as this [m]
  bool edges_in_dist{true};     ///< dist counts the world's edge and walls, not only obstacles
  int smoothing{1};             ///< sigma: half-width of the smoothing of G over the grid [cells]; 0: none
  bool global_path{true};       ///< heading to a path around standing obstacles (NF1) instead of to the goal
  double grid_resolution{0.05};  ///< cell size of the navigation function [m]
  double path_clearance{0.1};   ///< the navigation function keeps this much beyond the safety margin [m]
};

/// Calls f(info, field) for every key of the `dwa:` block, in the order of the documentation;
/// field is int&, double& or bool&.
template <class F>
void for_each_param(DwaParams& p, F&& f) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  f(ParamInfo{"control_period", "s", "shortest time the window's accelerations act over (set 1/planning_hz)", 1e-3,
              10},
    p.control_period);
  f(ParamInfo{"horizon", "s", "each (v, w) is rolled out as an arc this far ahead", 0.05, 60}, p.horizon);
  f(ParamInfo{"rollout_dt", "s", "sample step of a rollout", 1e-3, 10}, p.rollout_dt);
  f(ParamInfo{"v_samples", "", "speeds sampled across the dynamic window", 1, 201}, p.v_samples);
  f(ParamInfo{"w_samples", "", "turn rates sampled across the dynamic window", 1, 201}, p.w_samples);
  f(ParamInfo{"v_min", "m/s", "slowest forward speed tried (negative: reversing allowed)", -100, 0}, p.v_min);
  f(ParamInfo{"heading_weight", "", "alpha: weight of heading(v, w)", 0, inf}, p.heading_weight);
  f(ParamInfo{"clearance_weight", "", "beta: weight of dist(v, w), the clearance on the arc", 0, inf},
    p.clearance_weight);
  f(ParamInfo{"velocity_weight", "", "gamma: weight of velocity(v, w) = v / v_max", 0, inf}, p.velocity_weight);
  f(ParamInfo{"heading_time", "s", "heading taken at the pose this far along the arc, then braking at full deceleration",
              0, 60},
    p.heading_time);
  f(ParamInfo{"dist_cap", "m", "clearances above this score as this", 1e-3, inf}, p.dist_cap);
  f(ParamInfo{"edges_in_dist", "", "dist counts the world's edge and walls as obstacles, not only the bodies", 0, 1},
    p.edges_in_dist);
  f(ParamInfo{"smoothing", "", "sigma: half-width of the smoothing of G over the grid, in cells (0: none)", 0, 50},
    p.smoothing);
  f(ParamInfo{"global_path", "", "heading to the path around standing obstacles (NF1) instead of to the goal", 0, 1},
    p.global_path);
  f(ParamInfo{"grid_resolution", "m", "cell size of the navigation function of global_path", 0.005, 1},
    p.grid_resolution);
  f(ParamInfo{"path_clearance", "m", "distance the path of global_path keeps from obstacles, beyond the safety margin",
              0, 10},
    p.path_clearance);
}

}  // namespace ramp::planner
