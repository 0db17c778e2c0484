#pragma once
// Parameters of the planner, one struct per component (each defined in its component's
// header, units and defaults there), gathered in PlannerParams. They are filled from a
// scenario's `planner:` block (flat keys) through for_each_param(), which also documents them
// (scenarios/README.md is generated from it) and is what `--set planner.KEY=VALUE` reaches.

#include <cstdint>
#include <limits>
#include <string>

#include "planner/cost_terms.hpp"
#include "planner/dwa/dwa_params.hpp"
#include "planner/goal_controller.hpp"
#include "planner/genetic_operators.hpp"
#include "planner/ompl/ompl_params.hpp"
#include "planner/oracle/oracle_params.hpp"
#include "planner/param_info.hpp"
#include "planner/prediction.hpp"
#include "planner/tracking_controller.hpp"
#include "planner/trajectory_builder.hpp"

namespace ramp::planner {

/// Cycle rates of the deterministic executive.
struct CycleParams {
  double sensing_hz{15.0};   ///< rate of sensing cycles [1/s]
  double planning_hz{20.0};  ///< planning cycles per second of sim time (deterministic runs) [1/s]
};

/// Control cycles (Sec. III-B): their nominal length and the transition search within them.
struct ControlParams {
  double period{1.5};      ///< nominal control cycle: the population starts this far ahead [s]
  double min_period{0.5};  ///< no control cycle window shorter than this [s]
  int transition_steps{5};  ///< m: steps of the control cycle tried for a transition's start
  /// hybrid: switch onto a trajectory that stops at its first knot to turn in place (no corner
  /// curve fits there); false: only onto trajectories that curve through it.
  bool knot_stops{true};
  /// hybrid: where the executing trajectory's own path has no transition from the next control
  /// cycle's start, it stays in the population as it is (staying on it is always possible);
  /// false: that member cannot be switched onto, and any other wins the next control cycle.
  bool keep_executing{false};
};

/// Collision checking of trajectories against predicted obstacles (Sec. III-C).
struct CollisionParams {
  double safety_margin{0.02};  ///< extra distance that still counts as a collision [m]
  double margin_growth{0.1};   ///< margin added per second of prediction (obstacles' uncertainty) [m/s]
  bool exact_footprints{false};  ///< true: exact polygons; false: circles of the circumradius
  double min_horizon{3.0};     ///< check at least this far ahead, beyond the non-holonomic portion [s]
  double edge_clearance{0.05};  ///< room for tracking error kept from walls and the world's edge [m]
};

/// Imminent collision (Algorithm 1, Move): pause, and plan from where the robot stands.
struct ImminentParams {
  double t_thresh{1.0};   ///< pause when the executing trajectory collides within this [s]
  double resume_margin{0.5};  ///< resume only when the new trajectory is clear this much longer [s]
  double replan_after{2.0};   ///< paused this long, resume on any path replanned from where it stands [s]
  /// hybrid with arc_turns: paused replan_after or longer, a path that backing along an arc
  /// does not clear may start with a turn in place.
  bool turn_when_stuck{false};
  double evade_distance{0.4};  ///< paused and about to be hit: back off this far along the heading; 0: never [m]
  /// Resume only onto a trajectory that is collision-free over its whole checked portion (not
  /// only within t_thresh + resume_margin), unless standing where it is would be hit.
  bool resume_feasible_only{false};
  /// About to be hit whatever it does (standing too): besides backing off straight, drive
  /// forward, and (hybrid) along arcs either way, evade_distance far; take whichever is hit last.
  bool escape_arcs{false};
};

/// Adjust (Sec. III-D1): offset of the population by the robot's deviation from its trajectory.
struct AdjustParams {
  double threshold{0.01};  ///< offsets smaller than this change are not applied [m]
};

struct PlannerParams {
  std::string mode{"hybrid"};  ///< a registered planner's name (planner/registry.hpp)
  /// Named settings (planner/profile.hpp): `paper` (these defaults) or `tuned`.
  std::string profile{"paper"};
  int population{3};        ///< trajectories kept in the population
  CycleParams cycles;
  ControlParams control;
  CollisionParams collision;
  ImminentParams imminent;
  AdjustParams adjust;
  PredictionParams prediction;
  CostParams cost;
  ModifyParams modify;
  TrajectoryParams trajectory;
  TrackingParams tracking;
  DirectParams direct;
  OmplParams ompl;  ///< the `ompl` planner's block, `planner: {ompl: {...}}`
  OracleParams oracle;  ///< the `oracle:` block
  DwaParams dwa;  ///< the `dwa` planner's block, `planner: {dwa: {...}}`
};

/// Calls f(info, field) for every parameter kept flat under `planner:` (RAMP-H's, and the
/// `direct` mode's), `mode` excepted; field is int&, double& or bool&.
/// The order is the order of the documentation.
template <class P, class F>
void for_each_param(P& p, F&& f) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr double pi = 3.14159265358979323846;
  // population and cycles
  f(ParamInfo{"population", "", "trajectories kept in the population", 1, 1024}, p.population);
  f(ParamInfo{"sensing_hz", "Hz", "rate of sensing cycles", 1e-3, 1e4}, p.cycles.sensing_hz);
  f(ParamInfo{"planning_hz", "Hz", "planning cycles per second of sim time in deterministic runs", 1e-3, 1e5},
    p.cycles.planning_hz);
  // control cycles and transitions
  f(ParamInfo{"control_period", "s", "nominal control cycle: the population starts this far ahead", 0.05, 60},
    p.control.period);
  f(ParamInfo{"min_control_period", "s", "shortest control-cycle window", 0.01, 60}, p.control.min_period);
  f(ParamInfo{"transition_steps", "", "m: steps of a control cycle tried for the start of a transition", 1, 100},
    p.control.transition_steps);
  f(ParamInfo{"knot_stops", "", "hybrid: switch onto trajectories that stop at their first knot to turn in place", 0,
              1},
    p.control.knot_stops);
  f(ParamInfo{"keep_executing", "",
              "hybrid: the executing trajectory stays a candidate when its path has no transition from the next control cycle (1: on)",
              0, 1},
    p.control.keep_executing);
  // collision checking, imminent collision, adjust
  f(ParamInfo{"safety_margin", "m", "footprints closer than this count as colliding", 0, 10},
    p.collision.safety_margin);
  f(ParamInfo{"margin_growth", "m/s", "safety margin added per second of look-ahead of a prediction", 0, 10},
    p.collision.margin_growth);
  f(ParamInfo{"exact_footprints", "", "collision checks on exact polygons instead of circumcircles", 0, 1},
    p.collision.exact_footprints);
  f(ParamInfo{"check_horizon", "s", "collision check at least this far ahead (beyond the non-holonomic part)", 0,
              600},
    p.collision.min_horizon);
  f(ParamInfo{"edge_clearance", "m", "distance kept from walls and the world's edge, beyond the safety margin", 0, 10},
    p.collision.edge_clearance);
  f(ParamInfo{"t_thresh", "s", "pause when the executing trajectory collides within this", 0, 60},
    p.imminent.t_thresh);
  f(ParamInfo{"resume_margin", "s", "resume only on a trajectory clear for t_thresh plus this", 0, 60},
    p.imminent.resume_margin);
  f(ParamInfo{"replan_after", "s", "paused this long, resume on any path replanned from the robot's stop", 0, 600},
    p.imminent.replan_after);
  f(ParamInfo{"turn_when_stuck", "",
              "hybrid with arc_turns: paused replan_after or longer, a path may start with a turn in place where backing along an arc does not clear it (1: on)",
              0, 1},
    p.imminent.turn_when_stuck);
  f(ParamInfo{"evade_distance", "m", "paused and about to be hit where it stands: back off this far (0: never)", 0,
              10},
    p.imminent.evade_distance);
  f(ParamInfo{"resume_feasible_only", "", "resume only onto a trajectory collision-free over its checked portion", 0, 1},
    p.imminent.resume_feasible_only);
  f(ParamInfo{"escape_arcs", "",
              "about to be hit whatever it does: back off, drive on or turn away along arcs, whichever is hit last", 0,
              1},
    p.imminent.escape_arcs);
  f(ParamInfo{"adjust_threshold", "m", "adjust: smallest change of the offset that is applied", 0, 10},
    p.adjust.threshold);
  // prediction
  f(ParamInfo{"prediction_horizon", "s", "obstacle predictions trusted this far past their sensing", 0, 600},
    p.prediction.horizon);
  f(ParamInfo{"prediction_v_eps", "m/s", "an obstacle slower than this is predicted to stand", 0, inf},
    p.prediction.v_eps);
  f(ParamInfo{"prediction_w_eps", "rad/s", "a moving obstacle turning slower than this goes straight", 0, inf},
    p.prediction.w_eps);
  f(ParamInfo{"prediction_turn_time", "s", "a turning obstacle is predicted on its arc this long, then straight (0: the whole horizon)", 0, 600},
    p.prediction.turn_time);
  f(ParamInfo{"prediction_edges", "", "predicted obstacles stay inside the world's edges, sliding along one they drive into", 0, 1},
    p.prediction.edges);
  // cost (Eq. 9-11)
  f(ParamInfo{"time_weight", "", "C1: weight of the execution time T (Eq. 9)", 0, inf}, p.cost.time_weight);
  f(ParamInfo{"time_norm", "s", "a1: normalisation of T (Eq. 9)", 1e-9, inf}, p.cost.time_norm);
  f(ParamInfo{"heading_weight", "", "C2: weight of the heading change (Eq. 9)", 0, inf}, p.cost.heading_weight);
  f(ParamInfo{"heading_norm", "rad", "a2: normalisation of the heading change (Eq. 9)", 1e-9, inf},
    p.cost.heading_norm);
  f(ParamInfo{"collision_penalty", "s", "Q_T: infeasible penalty Q_T / T_coll (Eq. 11)", 0, inf},
    p.cost.collision_penalty);
  f(ParamInfo{"heading_penalty", "", "Q_theta: infeasible heading penalty (Eq. 11)", 0, inf},
    p.cost.heading_penalty);
  f(ParamInfo{"heading_penalty_norm", "rad", "M: normalisation of the infeasible heading penalty (Eq. 11)", 1e-9,
              inf},
    p.cost.heading_penalty_norm);
  f(ParamInfo{"clearance_weight", "", "C3: cost of passing closer than clearance_distance (0: the paper's cost)", 0,
              inf},
    p.cost.clearance_weight);
  f(ParamInfo{"clearance_distance", "m", "predicted gaps below this add C3 (1 - gap / distance)", 1e-6, inf},
    p.cost.clearance_distance);
  // modification (genetic operators)
  f(ParamInfo{"min_knot_spacing", "m", "consecutive knots at least this far apart", 0, inf},
    p.modify.min_knot_spacing);
  f(ParamInfo{"max_knots", "", "most knots between start and goal", 0, 64}, p.modify.max_interior_knots);
  f(ParamInfo{"initial_knots_min", "", "random initial paths: fewest knots between start and goal", 0, 64},
    p.modify.initial_knots_min);
  f(ParamInfo{"initial_knots_max", "", "random initial paths: most knots between start and goal", 0, 64},
    p.modify.initial_knots_max);
  f(ParamInfo{"change_sigma", "m", "std dev of the move of a knot by the change operator", 0, inf},
    p.modify.change_sigma);
  f(ParamInfo{"insert_sigma", "m", "insert: std dev about a point of the split segment (0: anywhere)", 0, inf},
    p.modify.insert_sigma);
  f(ParamInfo{"operator_draws", "", "random draws an operator may make before it gives up", 1, 1000},
    p.modify.max_draws);
  f(ParamInfo{"children_per_cycle", "", "new trajectories made by modify in each planning cycle", 0, 1000},
    p.modify.children_per_cycle);
  f(ParamInfo{"time_budget_ms", "ms",
              "--realtime and bridge: keep making children until this much of a planning cycle is spent (0: off)", 0,
              1000},
    p.modify.time_budget_ms);
  // trajectory generation
  f(ParamInfo{"sample_dt", "s", "sample step of trajectories", 1e-3, 10}, p.trajectory.dt);
  f(ParamInfo{"lambda_start", "", "first lambda of a corner curve's control points", 0.01, 0.99},
    p.trajectory.lambda_start);
  f(ParamInfo{"lambda_step", "", "decrement of lambda until the curve is feasible", 0.001, 0.5},
    p.trajectory.lambda_step);
  f(ParamInfo{"lambda_min", "", "smallest lambda tried", 0.001, 0.99}, p.trajectory.lambda_min);
  f(ParamInfo{"transition_lambda", "", "transition curve's first control point, fraction of the way", 0.001, 0.99},
    p.trajectory.transition_lambda);
  f(ParamInfo{"slow_curves", "", "drive tight curves slower (w <= w_max) instead of rejecting them", 0, 1},
    p.trajectory.slow_curves);
  f(ParamInfo{"curve_every_knot", "", "curve through every knot where a corner fits, not only the first (hybrid)", 0, 1},
    p.trajectory.curve_every_knot);
  f(ParamInfo{"joint_dw", "rad/s", "hybrid: largest jump of the turn rate where two pieces of a run meet (a curve and a straight, two curves): the speed there is capped at joint_dw over the jump of curvature (0: no cap)", 0, 10},
    p.trajectory.joint_dw);
  f(ParamInfo{"skip_tight_knots", "", "hybrid switches: aim past a first knot too sharp for any curve instead of stopping there", 0, 1},
    p.trajectory.skip_tight_knots);
  f(ParamInfo{"arc_turns", "", "hybrid: curve on an arc of the turning radius where the paper turns in place (no transition or corner fits); once under way never turn in place: paused, wait replan_after for an arc out, then back along an arc onto the way", 0, 1},
    p.trajectory.arc_turns);
  f(ParamInfo{"heading_tolerance", "rad", "headings closer than this need no transition", 0, pi},
    p.trajectory.heading_tolerance);
  // tracking controller
  f(ParamInfo{"track_kx", "1/s", "tracking: along-track gain", 0, inf}, p.tracking.kx);
  f(ParamInfo{"track_ky", "rad/m^2", "tracking: cross-track gain", 0, inf}, p.tracking.ky);
  f(ParamInfo{"track_kth", "1/m", "tracking: heading gain", 0, inf}, p.tracking.kth);
  f(ParamInfo{"track_keep_radius", "",
              "hybrid, once driven at w_max R: off a standing reference never turn tighter than the turning radius (speed held while the turn rate winds down)",
              0, 1},
    p.tracking.keep_radius);
  // direct mode
  f(ParamInfo{"direct_heading_gain", "1/s", "direct mode: turn rate per radian of heading error", 1e-6, inf},
    p.direct.heading_gain);
  f(ParamInfo{"direct_drive_threshold", "rad", "direct mode: drive forward only below this heading error", 1e-6, pi},
    p.direct.drive_threshold);
}

}  // namespace ramp::planner
