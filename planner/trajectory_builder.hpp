#pragma once
// Trajectories from holonomic paths (paper Sec. II and III-B).
//
// build_holonomic  the RAMP baseline: stop, turn in place, drive straight from rest to rest.
// build_hybrid     convert: the first two segments become a Bezier corner at K1, entered and left
//                  at speed; a transition (straight along the heading + a Bezier curve onto the
//                  path) first when the robot's heading does not match the first segment.
// build_transition switching from the trajectory being executed to another path within a
//                  control cycle, by the search over m steps of Sec. III-B.
//
// All fill an output Trajectory passed by reference (its storage is reused) and return a status;
// nothing throws. Inputs are checked: non-finite values, non-positive limits, a path whose K0 is
// not the start position give invalid_input and leave out untouched.

#include <cstdint>

#include "planner/path.hpp"
#include "planner/trajectory.hpp"
#include "planner/trajectory_state.hpp"
#include "planner/types.hpp"

namespace ramp::planner {

/// Parameters of the trajectory builders.
struct TrajectoryParams {
  double dt{0.1};                      ///< sample step of the trajectories, as the authors [s]
  double lambda_start{0.85};           ///< first lambda of a corner: legs (1 - lambda) min(|K0K1|, |K1K2|), X0 at lambda of the way K0 -> K1 when that is the shorter segment (bezier.hpp) [-]
  double lambda_step{0.05};            ///< lambda decrement per try [-]
  double lambda_min{0.05};             ///< smallest lambda tried [-]
  double transition_lambda{0.1};       ///< build_hybrid transition curve at P: X0 at this fraction of the way from the robot to P, as the authors [-]
  double transition_length_step{0.05}; ///< build_hybrid: step of the distance of P along the robot's heading [m]
  int transition_length_steps{40};     ///< build_hybrid: P tried at 1, 2, ... this many steps [-]
  int transition_m{5};                 ///< build_transition: number m of steps of the control cycle (the planner's default) [-]
  bool slow_curves{true};              ///< false: the paper's test, a curve must allow w <= w_max at full speed; true (default): drive tighter curves slower (check_curve) [-]
  bool curve_every_knot{false};        ///< true: after the first corner, a corner curve at every further knot where one fits (lambda search), so the run stops only at the goal or at a knot too sharp for any curve; false (default): the paper's, the holonomic remainder after K2 [-]
  bool skip_tight_knots{false};        ///< true: a switch whose first knot K1' is too sharp for any corner curve aims past it (K2', or further while the next is too sharp as well) rather than stopping there to turn in place, when that is feasible; false (default): the paper's, stop at K1' [-]
  bool arc_turns{false};               ///< true: where the hybrid builders would turn in place once under way (no transition fits the switch, no corner the knot), an arc of the turning radius (Limits::min_radius) toward the next knot instead, entered slowed to w_max R; false (default): the paper's turn in place [-]
  double joint_dw{0.0};                ///< > 0: where two pieces of a run meet with curvatures k1, k2, the speed is at most joint_dw / |k2 - k1|, so that the turn rate jumps by at most this there (the robot's is limited by alpha); 0 (default): the paper's, no such bound [rad/s]
  double heading_tolerance{1e-3};      ///< headings closer than this match: no transition, no rotation [rad]
  double knot_tolerance{1e-6};         ///< K0 must lie this close to the start position [m]
  double min_segment_length{1e-6};     ///< knots closer than this to the previous one are skipped [m]
  double rest_speed{1e-9};             ///< |v| or |w| below this counts as rest [m/s, rad/s]
};

enum class BuildStatus : std::uint8_t {
  ok,               ///< built as asked; its non-holonomic portion neither stops nor turns in place
  rotate_at_start,  ///< build_hybrid: heading mismatch and no feasible transition: it brakes to rest
                    ///< along the heading (if moving), turns in place to K1, then continues as a
                    ///< matched start (whose corner at K1 may in turn be a stop and turn)
  stop_at_knot,     ///< no feasible corner curve at K1 (K1' for transitions): it stops at K1 and turns in place
  no_switch,        ///< build_transition: no step gives a feasible transition; out untouched
  invalid_input,    ///< out untouched
};

const char* to_string(BuildStatus s);

/// RAMP baseline (holonomic mode): if moving, brake to rest along the current heading (a turn rate
/// is dropped); then at the start and at every knot where the heading changes, turn in place to
/// the next knot; straights from rest to rest. Coincident knots are skipped. No Bezier curve, so
/// nonholonomic_end_time() == start_time().
BuildStatus build_holonomic(const Path& path, const TrajectoryState& start, const Limits& limits,
                            const TrajectoryParams& params, Trajectory& out);

/// Hybrid conversion. path.knots[0] must be the start position (within knot_tolerance).
/// Heading matches K0->K1 (within heading_tolerance): straight K0 -> X0, Bezier corner at K1
/// (lambda search), straight X2 -> K2 ending at rest, then the holonomic remainder (turns in place
/// at K2..., straights). Speed is continuous: the straight before the curve ends at the speed the
/// curve takes (its entry speed for u'_max, or less when the straight is too short to reach it),
/// the curve's u-profile starts from it. With curve_every_knot the run goes on through K2, K3...
/// in corner curves (each a lambda search on its two segments, its entry leg after the previous
/// curve's exit) and ends at rest at the goal or at the first knot no curve fits; the holonomic
/// remainder starts there. When the longer run cannot be driven from the start speed, the
/// paper's run (to rest at K2) is taken.
/// Heading mismatch (Fig. 1b/1c): P = start + l (cos theta, sin theta) for l = step, 2 step, ...
/// (transition_length_steps tries, shortest first); a straight along the heading, a curve Cs at P
/// onto P->K1 (legs (1 - transition_lambda) l), a straight to the corner curve at K1 (lambda
/// search on P->K1->K2), a straight to K2, the holonomic remainder: up to two curves. When no l
/// fits a corner at K1: Cs and a straight to K1 ending at rest (stop_at_knot). When no l works at
/// all: rotate_at_start (also when at rest: turning in place only if no transition is feasible).
/// With arc_turns no turn in place once under way: where no transition fits, slowed along the
/// heading to w_max R, an arc of radius R = min_radius until the heading points at K1, then as
/// a matched start (ok, or stop_at_knot); the remainder's turns at knots are such arcs as well,
/// each from rest at its knot (see detail::append_remainder).
/// A negative start speed is first braked to rest. One-segment paths: no corner, the straight
/// (or the transition and a straight) ends at rest at K1.
BuildStatus build_hybrid(const Path& path, const TrajectoryState& start, const Limits& limits,
                         const TrajectoryParams& params, Trajectory& out);

/// Switching trajectories (Sec. III-B). The robot executes `current`; `target` starts at
/// K0' (meant to be current's position at the next control cycle t_to; only the line K0'->K1' is
/// used). For k = m, m-1, ..., 1 (latest first): t_k = t_from + k (t_to - t_from) / m,
/// s_k = current.state_at(t_k), X0 = s_k's position, X1 = the intersection of the ray from X0
/// along s_k's heading with the line K0'->K1' (ahead of X0, before the first control point of the
/// corner curve C' at K1'), X2 on that line beyond X1 at |X1 - X0| (less when C' is closer).
/// The first feasible k wins: out = current on [t_from, t_k] + Cs + straight to C' + C' + straight
/// to K2' (ending at rest; with curve_every_knot through the further knots as build_hybrid) +
/// holonomic remainder; t_switch = t_k. Feasible: Cs and C' pass
/// check_curve() and the speeds from s_k's speed can be driven without stopping. When current's
/// heading at t_k points along the line (current straight through K0'), X1 = K0' (a corner rounding
/// there); a robot already on the line needs no Cs. Steps where current turns in place or reverses
/// are skipped. No feasible k: no_switch. A C' infeasible for every lambda: stop_at_knot (Cs and a
/// straight to K1', turn in place); with skip_tight_knots the knots no corner fits at are
/// dropped first (out's knots are the rest) and stop_at_knot is only the fallback. out must not be
/// current.
BuildStatus build_transition(const Trajectory& current, double t_from, double t_to, int m, const Path& target,
                             const Limits& limits, const TrajectoryParams& params, Trajectory& out,
                             double& t_switch);

/// Whether step k (1..m) of build_transition gives a feasible transition (for tests and tools).
bool transition_step_feasible(const Trajectory& current, double t_from, double t_to, int m, int k,
                              const Path& target, const Limits& limits, const TrajectoryParams& params);

/// Holonomic remainder: from `pos` at heading `theta` (turning at w0 [rad/s]), through knots[from...]:
/// a turn in place where the heading changes (the first one also stops w0), a straight from rest
/// to rest to each knot. Returns the final heading [rad].
double append_holonomic(Trajectory& out, Vec2 pos, double theta, double w0, const Knots& knots,
                        std::size_t from, const Limits& limits, const TrajectoryParams& params);

}  // namespace ramp::planner
