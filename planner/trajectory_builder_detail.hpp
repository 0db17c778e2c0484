#pragma once
// Internal helpers shared by the builders (trajectory_builder.cpp, hybrid_builder.cpp,
// transition_builder.cpp). Not part of the planner's API.

#include <cstddef>

#include "planner/trajectory_builder.hpp"

namespace ramp::planner {
class SpeedChain;
}

namespace ramp::planner::detail {

bool valid_limits(const Limits& l);
bool valid_params(const TrajectoryParams& p);
bool valid_state(const TrajectoryState& s);
bool valid_knots(const Knots& k);
/// Everything finite and positive where it must be, K0 at the start position.
bool valid_build_input(const Path& path, const TrajectoryState& start, const Limits& limits,
                       const TrajectoryParams& params);

/// Number of lambdas tried: lambda_start, lambda_start - step, ... >= lambda_min.
int lambda_tries(const TrajectoryParams& p);
/// lambda of try i: lambda_start - i lambda_step.
inline double lambda_at(const TrajectoryParams& p, int i) { return p.lambda_start - i * p.lambda_step; }
/// Last try whose lambda is in (0, 1), -1 if none.
int last_lambda_try(const TrajectoryParams& p);
/// Necessary for every corner of the same shape with legs no longer than the checked one's:
/// R_min and (the paper's test) w_r scale with the legs. Lets a lambda search stop early.
bool corner_may_fit(const CurveCheck& k, const Limits& limits, bool slow_curves);

/// First index >= from whose knot is farther than min_len from pos (knots.size() if none).
std::size_t next_knot(const Knots& k, std::size_t from, const Vec2& pos, double min_len);

Vec2 unit(double theta);
double heading_of(const Vec2& d);  ///< [rad]

/// Straight braking from speed v to rest along theta; returns where it stops.
Vec2 append_brake(Trajectory& out, const Vec2& pos, double theta, double v, const Limits& limits);
/// Turn in place by dtheta from theta, starting at turn rate w0, ending at rest.
void append_turn(Trajectory& out, const Vec2& pos, double theta, double w0, double dtheta, const Limits& limits);
/// Bring a turn rate w0 to rest in place.
void append_stop_turning(Trajectory& out, const Vec2& pos, double theta, double w0, const Limits& limits);
/// Straight from rest to rest, from -> to (distinct points).
void append_rest_to_rest(Trajectory& out, const Vec2& from, const Vec2& to, const Limits& limits);

/// Turn in place from theta (turn rate w0) to face `to`, then straight from rest to rest at `to`
/// (one leg of append_holonomic); returns the heading.
double append_holonomic_leg(Trajectory& out, const Vec2& pos, double theta, double w0, const Vec2& to,
                            const Limits& limits, const TrajectoryParams& params);

/// An arc of radius R from (pos, theta) to where the heading points at a target.
struct ArcTurn {
  double curvature{0.0};  ///< signed, > 0 the centre on the left [1/m]
  double length{0.0};     ///< distance driven, >= 0 (backwards: in reverse) [m]
  Vec2 end{0.0, 0.0};     ///< where it ends
  double heading{0.0};    ///< heading there [rad]
};
/// Forwards: the arc turning toward `target` (the side it lies on), or the other way round when
/// `target` lies within R of that side's centre; false only for a target at pos (where the two
/// turning circles touch) or radius <= 0. Backwards: in reverse, the heading turning toward
/// `target`, the centre on the side away from it (a signed distance of -length, so the heading
/// turns by -length * curvature); false only for a target at pos or radius <= 0.
bool arc_toward(const Vec2& pos, double theta, const Vec2& target, double radius, ArcTurn& arc,
                bool backwards = false);

/// The hybrid builders' remainder from rest at pos, heading theta, through k[from..]: the
/// holonomic remainder (append_holonomic), or with prm.arc_turns an arc of limits.min_radius
/// and a straight, from rest to rest, to each knot (a turn in place only where no arc ends
/// short of it). Returns the final heading.
double append_remainder(Trajectory& out, Vec2 pos, double theta, const Knots& k, std::size_t from,
                        const Limits& limits, const TrajectoryParams& prm);

/// Where a non-holonomic run ends at rest: at knot `end`, with this heading [rad].
struct RunEnd {
  std::size_t end{0};
  double heading{0.0};
};
/// The end of a run whose chain so far ends at `from`, after a corner at k[prev], on the segment
/// k[prev] -> k[next]: the straight to k[next], ending at rest there; with curve_every_knot,
/// corner curves at k[next] and the further knots first (see build_hybrid). Then the speeds from
/// v; when the curved run cannot be driven, the straight alone. False if neither can (the chain
/// is left with the straight).
bool plan_run_end(SpeedChain& chain, const Vec2& from, const Knots& k, std::size_t prev, std::size_t next,
                  double v, const Limits& limits, const TrajectoryParams& prm, RunEnd& end);
/// After a planned run: its pieces, then the holonomic remainder from where it ends at rest.
void append_run(Trajectory& out, const SpeedChain& chain, const Knots& k, const RunEnd& end, const Limits& limits,
                const TrajectoryParams& prm);

}  // namespace ramp::planner::detail
