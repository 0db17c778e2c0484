#pragma once
// Parameters of the OMPL replanning baseline (`ompl`, planner/ompl/ompl_planner.hpp), the
// scenario's `planner: {ompl: {...}}` block. Plain C++: this header needs no OMPL, so every
// build reads and documents the block, with OMPL or without.

#include "planner/param_info.hpp"

namespace ramp::planner {

struct OmplParams {
  /// Turning radius of the Dubins space, in units of v_max / w_max [-]: at >= 1 every arc of a
  /// path may be driven at full speed within w_max.
  double turning_radius_factor{1.0};
  double range{0.8};             ///< RRTConnect's range: the longest motion added to a tree [m]
  int iterations{300};           ///< lockstep runs: RRTConnect iterations a plan may take [-]
  double time_limit{0.05};       ///< real-time runs: wall time a plan's search may take [s]
  int simplify_steps{40};        ///< attempts of reduceVertices and of shortcutPath on a path found [-]
  double replan_period{1.0};     ///< replan at least this often while a path is followed [s]
  double check_horizon{5.0};     ///< paths are checked against the predictions this far ahead [s]
  double brake_time{1.0};        ///< brake when the followed path collides within this [s]
  double resume_time{1.5};       ///< braked, move on only on a path clear for this long [s]
  double safety_margin{0.05};    ///< footprints closer than this collide [m]
  double margin_growth{0.1};     ///< margin added per second of look-ahead of a prediction [m/s]
  double edge_clearance{0.05};   ///< distance kept from walls and the world's edge, beyond the margin [m]
  /// true: a state is checked against the predictions at the time the robot would reach it;
  /// false: against the obstacles frozen where they are at planning time (margin still growing).
  bool time_aware{true};
  double goal_heading_spread{1.5708};  ///< goal headings drawn within this of the start-to-goal bearing [rad]
  double check_step{0.03};       ///< spacing of the states checked along a motion [m]
};

/// Calls f(info, field) for every key of the `ompl:` block, in the order of the documentation.
template <class F>
void for_each_param(OmplParams& p, F&& f) {
  constexpr double pi = 3.14159265358979323846;
  f(ParamInfo{"turning_radius_factor", "", "Dubins turning radius in units of v_max / w_max (>= 1: arcs at full speed)",
              1, 100},
    p.turning_radius_factor);
  f(ParamInfo{"range", "m", "RRTConnect range: longest motion added to a tree", 0.01, 100}, p.range);
  f(ParamInfo{"iterations", "", "lockstep runs: RRTConnect iterations a plan may take", 1, 10000000}, p.iterations);
  f(ParamInfo{"time_limit", "s", "real-time runs: wall time a plan's search may take", 1e-4, 60}, p.time_limit);
  f(ParamInfo{"simplify_steps", "", "reduceVertices and shortcutPath attempts on a path found", 0, 100000},
    p.simplify_steps);
  f(ParamInfo{"replan_period", "s", "replan at least this often while following a path", 0.01, 600},
    p.replan_period);
  f(ParamInfo{"check_horizon", "s", "paths are checked against the predictions this far ahead", 0.1, 600},
    p.check_horizon);
  f(ParamInfo{"brake_time", "s", "brake when the followed path collides within this", 0, 60}, p.brake_time);
  f(ParamInfo{"resume_time", "s", "braked, move on only on a path clear this long", 0, 60}, p.resume_time);
  f(ParamInfo{"safety_margin", "m", "footprints closer than this collide", 0, 10}, p.safety_margin);
  f(ParamInfo{"margin_growth", "m/s", "margin added per second of look-ahead of a prediction", 0, 10},
    p.margin_growth);
  f(ParamInfo{"edge_clearance", "m", "distance kept from walls and the world's edge, beyond the margin", 0, 10},
    p.edge_clearance);
  f(ParamInfo{"time_aware", "", "check states at the time the robot reaches them (false: obstacles frozen)", 0, 1},
    p.time_aware);
  f(ParamInfo{"goal_heading_spread", "rad", "goal headings drawn within this of the start-to-goal bearing", 0, pi},
    p.goal_heading_spread);
  f(ParamInfo{"check_step", "m", "spacing of the states checked along a motion", 1e-3, 1}, p.check_step);
}

}  // namespace ramp::planner
