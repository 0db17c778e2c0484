// Shared pieces of the builders and build_holonomic (the RAMP baseline).

#include "planner/trajectory_builder.hpp"

#include <cmath>

#include "planner/speed_chain.hpp"
#include "planner/trajectory_builder_detail.hpp"

namespace ramp::planner {

const char* to_string(BuildStatus s) {
  switch (s) {
    case BuildStatus::ok: return "ok";
    case BuildStatus::rotate_at_start: return "rotate_at_start";
    case BuildStatus::stop_at_knot: return "stop_at_knot";
    case BuildStatus::no_switch: return "no_switch";
    case BuildStatus::invalid_input: return "invalid_input";
  }
  return "?";
}

namespace detail {

bool valid_limits(const Limits& l) {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  return pos(l.v) && pos(l.w) && pos(l.a) && pos(l.alpha) && std::isfinite(l.min_radius) && l.min_radius >= 0.0;
}

bool valid_params(const TrajectoryParams& p) {
  return std::isfinite(p.dt) && p.dt > 0.0 && std::isfinite(p.lambda_start) && std::isfinite(p.lambda_step) &&
         std::isfinite(p.lambda_min) && p.lambda_step >= 0.0 && std::isfinite(p.transition_lambda) &&
         p.transition_lambda >= 0.0 && p.transition_lambda < 1.0 && std::isfinite(p.transition_length_step) &&
         p.transition_length_step > 0.0 && p.transition_length_steps >= 0 && p.transition_length_steps <= 100000 &&
         std::isfinite(p.heading_tolerance) && p.heading_tolerance >= 0.0 && std::isfinite(p.knot_tolerance) &&
         std::isfinite(p.min_segment_length) && p.min_segment_length >= 0.0 && std::isfinite(p.rest_speed);
}

bool valid_state(const TrajectoryState& s) {
  return std::isfinite(s.t) && std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.theta) &&
         std::isfinite(s.v) && std::isfinite(s.w);
}

bool valid_knots(const Knots& k) {
  if (k.empty()) return false;
  for (const Vec2& p : k)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
  return true;
}

bool valid_build_input(const Path& path, const TrajectoryState& start, const Limits& limits,
                       const TrajectoryParams& params) {
  return valid_limits(limits) && valid_params(params) && valid_state(start) && valid_knots(path.knots) &&
         (path.knots[0] - start.position()).norm() <= params.knot_tolerance;
}

int lambda_tries(const TrajectoryParams& p) {
  if (!(p.lambda_step > 0.0)) return 1;
  const double n = std::floor((p.lambda_start - p.lambda_min) / p.lambda_step + 1e-9);
  return n < 0.0 ? 1 : 1 + static_cast<int>(std::min(n, 1000.0));
}

int last_lambda_try(const TrajectoryParams& p) {
  for (int i = lambda_tries(p) - 1; i >= 0; --i)
    if (lambda_at(p, i) > 0.0 && lambda_at(p, i) < 1.0) return i;
  return -1;
}

bool corner_may_fit(const CurveCheck& k, const Limits& limits, bool slow_curves) {
  return k.r_min >= limits.min_radius * (1.0 - 1e-12) && (slow_curves || k.w_r <= limits.w * (1.0 + 1e-12));
}

std::size_t next_knot(const Knots& k, std::size_t from, const Vec2& pos, double min_len) {
  while (from < k.size() && (k[from] - pos).norm() <= min_len) ++from;
  return from;
}

Vec2 unit(double theta) { return {std::cos(theta), std::sin(theta)}; }

double heading_of(const Vec2& d) { return std::atan2(d.y(), d.x()); }

Vec2 append_brake(Trajectory& out, const Vec2& pos, double theta, double v, const Limits& limits) {
  Profile1D p;
  compute_velocity_profile(0.0, v, 0.0, limits.v, limits.a, p);
  out.add_straight(pos, unit(theta), p);
  return pos + unit(theta) * p.end().p;
}

void append_turn(Trajectory& out, const Vec2& pos, double theta, double w0, double dtheta, const Limits& limits) {
  Profile1D q;
  compute_profile({0.0, w0, dtheta, 0.0, limits.w, limits.alpha}, q);
  out.add_rotation(pos, theta, q);
}

void append_stop_turning(Trajectory& out, const Vec2& pos, double theta, double w0, const Limits& limits) {
  Profile1D q;
  compute_velocity_profile(0.0, w0, 0.0, limits.w, limits.alpha, q);
  out.add_rotation(pos, theta, q);
}

void append_rest_to_rest(Trajectory& out, const Vec2& from, const Vec2& to, const Limits& limits) {
  const Vec2 d = to - from;
  const double len = d.norm();
  Profile1D p;
  compute_profile({0.0, 0.0, len, 0.0, limits.v, limits.a}, p);
  out.add_straight(from, d / len, p);
}

double append_holonomic_leg(Trajectory& out, const Vec2& pos, double theta, double w0, const Vec2& to,
                            const Limits& limits, const TrajectoryParams& params) {
  const double heading = heading_of(to - pos);
  const double dtheta = wrap_angle(heading - theta);
  if (std::abs(dtheta) > params.heading_tolerance || std::abs(w0) > params.rest_speed)
    append_turn(out, pos, theta, w0, dtheta, limits);
  append_rest_to_rest(out, pos, to, limits);
  return heading;
}

bool arc_toward(const Vec2& pos, double theta, const Vec2& target, double radius, ArcTurn& arc, bool backwards) {
  if (!(radius > 0.0)) return false;
  constexpr double two_pi = 2.0 * 3.14159265358979323846;
  const Vec2 e = unit(theta), d = target - pos;
  const int near_side = e.x() * d.y() - e.y() * d.x() >= 0.0 ? 1 : -1;
  // Forwards the centre is on the target's side first; backwards the heading turns toward the
  // target with the centre on the other side, which the target always lies outside of.
  const int first = backwards ? -near_side : near_side;
  for (const int side : {first, -first}) {
    if (backwards && side != first) break;
    const Vec2 c = pos + Vec2(-e.y(), e.x()) * (side * radius);  // the turning circle's centre
    const Vec2 g = target - c;
    const double dist = g.norm();
    if (!(dist > radius * (1.0 + 1e-9))) continue;  // target on or inside this circle: the other side
    // About c the robot is at angle a0; its heading points at target from angle a1, where the
    // tangent from target touches the circle on the side it drives (forwards or backwards alike:
    // the heading at angle a is a + side pi/2 either way). It goes round by `way`.
    const double a0 = heading_of(pos - c);
    const double a1 = heading_of(g) - side * std::acos(radius / dist);
    const int way = backwards ? -side : side;
    double psi = std::fmod(way * (a1 - a0), two_pi);
    if (psi < 0.0) psi += two_pi;
    if (psi > two_pi - 1e-9) psi = 0.0;
    const double a_end = a0 + way * psi;
    arc.curvature = side / radius;
    arc.length = psi * radius;
    arc.end = c + Vec2(std::cos(a_end), std::sin(a_end)) * radius;
    arc.heading = wrap_angle(theta + way * psi);
    return true;
  }
  return false;
}

double append_remainder(Trajectory& out, Vec2 pos, double theta, const Knots& k, std::size_t from,
                        const Limits& limits, const TrajectoryParams& prm) {
  if (!prm.arc_turns) return append_holonomic(out, pos, theta, 0.0, k, from, limits, prm);
  SpeedChain chain;
  for (std::size_t i = from; i < k.size(); ++i) {
    if ((k[i] - pos).norm() <= prm.min_segment_length) continue;
    ArcTurn arc;
    bool curved = false;
    if (std::abs(wrap_angle(heading_of(k[i] - pos) - theta)) > prm.heading_tolerance &&
        arc_toward(pos, theta, k[i], limits.min_radius, arc) && (k[i] - arc.end).norm() > prm.min_segment_length) {
      chain.clear();
      chain.add_arc(pos, theta, arc.curvature, arc.length);
      chain.add_straight(arc.end, k[i]);
      if ((curved = chain.plan(0.0, 0.0, limits, prm.joint_dw))) {
        chain.append_to(out, limits);
        theta = heading_of(k[i] - arc.end);
      }
    }
    if (!curved) theta = append_holonomic_leg(out, pos, theta, 0.0, k[i], limits, prm);
    pos = k[i];
  }
  return theta;
}

}  // namespace detail

double append_holonomic(Trajectory& out, Vec2 pos, double theta, double w0, const Knots& knots,
                        std::size_t from, const Limits& limits, const TrajectoryParams& params) {
  using namespace detail;
  for (std::size_t i = from; i < knots.size(); ++i) {
    if ((knots[i] - pos).norm() <= params.min_segment_length) continue;
    theta = append_holonomic_leg(out, pos, theta, w0, knots[i], limits, params);
    w0 = 0.0;
    pos = knots[i];
  }
  if (std::abs(w0) > params.rest_speed) append_stop_turning(out, pos, theta, w0, limits);
  return theta;
}

BuildStatus build_holonomic(const Path& path, const TrajectoryState& start, const Limits& limits,
                            const TrajectoryParams& params, Trajectory& out) {
  using namespace detail;
  if (!valid_build_input(path, start, limits, params)) return BuildStatus::invalid_input;
  out.reset(start);
  out.set_knots(path.knots);
  Vec2 pos = start.position();
  double w0 = start.w;
  if (std::abs(start.v) > params.rest_speed) {
    pos = append_brake(out, pos, start.theta, start.v, limits);
    w0 = 0.0;  // the turn rate is dropped while braking straight
  }
  const std::size_t i1 = next_knot(path.knots, 1, path.knots[0], params.min_segment_length);
  if (i1 < path.knots.size())
    out.set_heading_change(std::abs(wrap_angle(heading_of(path.knots[i1] - path.knots[0]) - start.theta)));
  append_holonomic(out, pos, start.theta, w0, path.knots, 1, limits, params);
  out.finish(params.dt);
  return BuildStatus::ok;
}

namespace detail {

namespace {

/// Adds the run's end to chain (see plan_run_end); curved: corners through the further knots.
RunEnd add_run_end(SpeedChain& chain, Vec2 from, const Knots& k, std::size_t prev, std::size_t next, bool curved,
                   const Limits& limits, const TrajectoryParams& prm) {
  const int last = last_lambda_try(prm);
  // Each corner takes two pieces; the straight to the end one more.
  while (curved && last >= 0 && chain.size() + 3 <= SpeedChain::kMaxPieces) {
    const std::size_t after = next_knot(k, next + 1, k[next], prm.min_segment_length);
    if (after >= k.size()) break;
    const double room = (k[next] - from).norm();  // the corner's entry leg must fit after `from`
    bool placed = false;
    for (int i = 0; i <= last && !placed; ++i) {
      const double lambda = lambda_at(prm, i);
      if (!(lambda > 0.0 && lambda < 1.0)) continue;
      const BezierCurve c = place_corner(k[prev], k[next], k[after], lambda);
      if ((c.x0 - c.x1).norm() > room) break;  // legs only grow as lambda falls
      const CurveCheck kc = check_curve(c, limits, prm.slow_curves);
      if (!kc.feasible) continue;
      chain.add_straight(from, c.x0);
      chain.add_curve(c, kc);
      from = c.x2;
      prev = next;
      next = after;
      placed = true;
    }
    if (!placed) break;
  }
  chain.add_straight(from, k[next]);
  return {next, heading_of(k[next] - k[prev])};
}

}  // namespace

bool plan_run_end(SpeedChain& chain, const Vec2& from, const Knots& k, std::size_t prev, std::size_t next,
                  double v, const Limits& limits, const TrajectoryParams& prm, RunEnd& end) {
  const int base = chain.size();
  end = add_run_end(chain, from, k, prev, next, prm.curve_every_knot, limits, prm);
  if (chain.plan(v, 0.0, limits, prm.joint_dw)) return true;
  if (end.end == next) return false;  // nothing curved to drop
  chain.truncate(base);
  end = add_run_end(chain, from, k, prev, next, false, limits, prm);
  return chain.plan(v, 0.0, limits, prm.joint_dw);
}

void append_run(Trajectory& out, const SpeedChain& chain, const Knots& k, const RunEnd& end, const Limits& limits,
                const TrajectoryParams& prm) {
  chain.append_to(out, limits);
  append_remainder(out, k[end.end], end.heading, k, end.end + 1, limits, prm);
}

}  // namespace detail

}  // namespace ramp::planner
