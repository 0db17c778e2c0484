// build_hybrid: the paper's convert (Sec. II, Fig. 1).

#include <algorithm>
#include <cmath>

#include "planner/speed_chain.hpp"
#include "planner/trajectory_builder.hpp"
#include "planner/trajectory_builder_detail.hpp"

namespace ramp::planner {

namespace {

using namespace detail;

/// Straight from -> X0, corner at k[i1] (lambda search), straight X2 -> k[i2] ending at rest (or
/// the curved run on, see plan_run_end), the holonomic remainder; after the pieces already in
/// chain (none, or an arc turn ending at `from`), entered at speed v at the chain's start (along
/// from -> k[i1] when it is empty). Appended on success.
bool append_corner_run(Trajectory& out, const Vec2& from, double v, const Knots& k, std::size_t i1, std::size_t i2,
                       const Limits& limits, const TrajectoryParams& prm, SpeedChain& chain) {
  const int base = chain.size();
  const int last = last_lambda_try(prm);
  if (last < 0) return false;
  // The largest legs first: if even they are too tight, no lambda is feasible.
  if (!corner_may_fit(check_curve(place_corner(from, k[i1], k[i2], lambda_at(prm, last)), limits, prm.slow_curves),
                      limits, prm.slow_curves))
    return false;
  for (int i = 0; i <= last; ++i) {
    const double lambda = lambda_at(prm, i);
    if (!(lambda > 0.0 && lambda < 1.0)) continue;
    const BezierCurve c = place_corner(from, k[i1], k[i2], lambda);
    const CurveCheck kc = check_curve(c, limits, prm.slow_curves);
    if (!kc.feasible) continue;
    chain.truncate(base);
    chain.add_straight(from, c.x0);
    chain.add_curve(c, kc);
    RunEnd end;
    if (plan_run_end(chain, c.x2, k, i1, i2, v, limits, prm, end)) {
      append_run(out, chain, k, end, limits, prm);
      return true;
    }
  }
  return false;
}

/// Straight from pos (speed v) to rest at `to`; the 1-DOF profile brakes through and returns when
/// the segment is shorter than the braking distance.
void append_straight_to_rest(Trajectory& out, const Vec2& pos, double v, const Vec2& to, const Limits& limits) {
  const Vec2 d = to - pos;
  const double len = d.norm();
  Profile1D p;
  compute_profile({0.0, v, len, 0.0, limits.v, limits.a}, p);
  out.add_straight(pos, d / len, p);
}

/// Heading already along pos -> k[i1]: corner at k[i1] and the holonomic remainder.
BuildStatus append_matched(Trajectory& out, const Vec2& pos, double v, const Knots& k, std::size_t i1,
                           std::size_t i2, const Limits& limits, const TrajectoryParams& prm, SpeedChain& chain) {
  chain.clear();
  if (i2 >= k.size()) {  // one segment left: straight to the goal, ending at rest
    append_straight_to_rest(out, pos, v, k[i1], limits);
    return BuildStatus::ok;
  }
  if (append_corner_run(out, pos, v, k, i1, i2, limits, prm, chain)) return BuildStatus::ok;
  append_straight_to_rest(out, pos, v, k[i1], limits);  // no feasible corner: stop and turn at K1
  append_remainder(out, k[i1], heading_of(k[i1] - pos), k, i2, limits, prm);
  return BuildStatus::stop_at_knot;
}

/// arc_turns, where no transition fits: slowed along the heading to the arc's speed (w_max R),
/// an arc of the turning radius R until the heading points at K1, then as append_matched. False
/// (nothing appended) when no arc ends farther than min_segment_length from K1 or the speeds fail.
bool append_arc_turn(Trajectory& out, const Vec2& pos, double theta, double v, const Knots& k, std::size_t i1,
                     std::size_t i2, const Limits& limits, const TrajectoryParams& prm, SpeedChain& chain,
                     BuildStatus& status) {
  const double radius = limits.min_radius;
  const double v_arc = std::min(limits.v, limits.w * radius);
  const double slow = v > v_arc ? (v * v - v_arc * v_arc) / (2.0 * limits.a) : 0.0;  // [m]
  const Vec2 a = pos + unit(theta) * slow;
  ArcTurn arc;
  if (!arc_toward(a, theta, k[i1], radius, arc) || !((k[i1] - arc.end).norm() > prm.min_segment_length)) return false;
  chain.clear();
  chain.add_straight(pos, a);
  chain.add_arc(a, theta, arc.curvature, arc.length);
  status = BuildStatus::ok;
  if (i2 < k.size() && append_corner_run(out, arc.end, v, k, i1, i2, limits, prm, chain)) return true;
  chain.truncate(2);  // no corner at K1 (or the goal): straight to K1, ending at rest
  chain.add_straight(arc.end, k[i1]);
  if (!chain.plan(v, 0.0, limits, prm.joint_dw)) return false;
  chain.append_to(out, limits);
  append_remainder(out, k[i1], heading_of(k[i1] - arc.end), k, i2, limits, prm);
  if (i2 < k.size()) status = BuildStatus::stop_at_knot;
  return true;
}

/// Fig. 1c: straight along the heading to X0 of Cs, Cs at P onto P -> K1, then the corner at K1
/// (with_corner) or a straight to K1 ending at rest. Appended on success.
bool append_transition(Trajectory& out, const Vec2& pos, double theta, double v, const Knots& k, std::size_t i1,
                       std::size_t i2, bool with_corner, const Limits& limits, const TrajectoryParams& prm,
                       SpeedChain& chain) {
  const Vec2 e = unit(theta);
  const double lt = prm.transition_lambda;
  const int last = last_lambda_try(prm);
  const double l2 = i2 < k.size() ? (k[i2] - k[i1]).norm() : 0.0;
  for (int s = 1; s <= prm.transition_length_steps; ++s) {
    const double l = s * prm.transition_length_step;  // distance of P along the heading [m]
    const Vec2 p = pos + e * l;
    const Vec2 g = k[i1] - p;
    const double lg = g.norm();
    const double hs = (1.0 - lt) * l;  // legs of Cs [m]
    if (!(lg > prm.min_segment_length) || hs >= lg) continue;
    const BezierCurve cs(pos + e * (lt * l), p, p + g * (hs / lg));
    const CurveCheck ks = check_curve(cs, limits, prm.slow_curves);
    if (!ks.feasible) continue;
    if (!with_corner) {  // Cs, straight to K1 at rest
      chain.clear();
      chain.add_straight(pos, cs.x0);
      chain.add_curve(cs, ks);
      chain.add_straight(cs.x2, k[i1]);
      if (!chain.plan(v, 0.0, limits, prm.joint_dw)) continue;
      chain.append_to(out, limits);
      append_remainder(out, k[i1], heading_of(g), k, i2, limits, prm);
      return true;
    }
    // Tries whose corner begins after Cs ends: legs (1 - lambda) min(lg, l2) <= lg - hs.
    int fit = last;
    while (fit >= 0 && (1.0 - lambda_at(prm, fit)) * std::min(lg, l2) > lg - hs) --fit;
    if (fit < 0 || !corner_may_fit(check_curve(place_corner(p, k[i1], k[i2], lambda_at(prm, fit)), limits,
                                               prm.slow_curves),
                                   limits, prm.slow_curves))
      continue;
    for (int i = 0; i <= fit; ++i) {
      const double lambda = lambda_at(prm, i);
      if (!(lambda > 0.0 && lambda < 1.0)) continue;
      const BezierCurve c = place_corner(p, k[i1], k[i2], lambda);
      const CurveCheck kc = check_curve(c, limits, prm.slow_curves);
      if (!kc.feasible) continue;
      chain.clear();
      chain.add_straight(pos, cs.x0);
      chain.add_curve(cs, ks);
      chain.add_straight(cs.x2, c.x0);
      chain.add_curve(c, kc);
      RunEnd end;
      if (!plan_run_end(chain, c.x2, k, i1, i2, v, limits, prm, end)) continue;
      append_run(out, chain, k, end, limits, prm);
      return true;
    }
  }
  return false;
}

}  // namespace

BuildStatus build_hybrid(const Path& path, const TrajectoryState& start, const Limits& limits,
                         const TrajectoryParams& params, Trajectory& out) {
  if (!valid_build_input(path, start, limits, params)) return BuildStatus::invalid_input;
  const Knots& k = path.knots;
  out.reset(start);
  out.set_knots(k);
  Vec2 pos = start.position();
  double theta = start.theta, v = start.v, w0 = start.w;
  if (v < -params.rest_speed) {  // moving backwards: brake to rest first
    pos = append_brake(out, pos, theta, v, limits);
    v = w0 = 0.0;
  }
  std::size_t i1 = next_knot(k, 1, pos, params.min_segment_length);
  if (i1 < k.size()) out.set_heading_change(std::abs(wrap_angle(heading_of(k[i1] - k[0]) - start.theta)));
  SpeedChain chain;
  BuildStatus status = BuildStatus::ok;
  if (i1 >= k.size()) {  // already at the goal: come to rest
    if (std::abs(v) > params.rest_speed) pos = append_brake(out, pos, theta, v, limits);
    if (std::abs(w0) > params.rest_speed) append_stop_turning(out, pos, theta, w0, limits);
  } else {
    std::size_t i2 = next_knot(k, i1 + 1, k[i1], params.min_segment_length);
    const double mismatch = wrap_angle(heading_of(k[i1] - pos) - theta);
    if (std::abs(mismatch) <= params.heading_tolerance) {
      status = append_matched(out, pos, v, k, i1, i2, limits, params, chain);
    } else if (i2 < k.size() && append_transition(out, pos, theta, v, k, i1, i2, true, limits, params, chain)) {
      status = BuildStatus::ok;
    } else if (append_transition(out, pos, theta, v, k, i1, i2, false, limits, params, chain)) {
      status = i2 < k.size() ? BuildStatus::stop_at_knot : BuildStatus::ok;  // no corner fits at K1
    } else if (params.arc_turns && append_arc_turn(out, pos, theta, v, k, i1, i2, limits, params, chain, status)) {
      // an arc of the turning radius onto K1 (status set by it)
    } else {
      // No transition: brake to rest along the heading, turn in place to K1, continue matched.
      status = BuildStatus::rotate_at_start;
      if (std::abs(v) > params.rest_speed) {
        pos = append_brake(out, pos, theta, v, limits);
        w0 = 0.0;
      }
      i1 = next_knot(k, i1, pos, params.min_segment_length);
      if (i1 >= k.size()) {
        if (std::abs(w0) > params.rest_speed) append_stop_turning(out, pos, theta, w0, limits);
      } else {
        i2 = next_knot(k, i1 + 1, k[i1], params.min_segment_length);
        append_turn(out, pos, theta, w0, wrap_angle(heading_of(k[i1] - pos) - theta), limits);
        append_matched(out, pos, 0.0, k, i1, i2, limits, params, chain);
      }
    }
  }
  out.finish(params.dt);
  return status;
}

}  // namespace ramp::planner
