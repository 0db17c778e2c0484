// build_transition: switching trajectories within a control cycle (paper Sec. III-B, Fig. 3).

#include <algorithm>
#include <cmath>

#include "planner/speed_chain.hpp"
#include "planner/trajectory_builder.hpp"
#include "planner/trajectory_builder_detail.hpp"

namespace ramp::planner {

namespace {

using namespace detail;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

constexpr int kMaxCorners = 24;

/// The target's first segment and its feasible corners C' at K1' (one per lambda, largest first).
struct Target {
  Vec2 k0{0.0, 0.0};
  Vec2 g{1.0, 0.0};  ///< unit direction K0' -> K1'
  double l1{0.0};    ///< |K1' - K0'| [m]
  std::size_t j1{0}, j2{0};
  bool has_k2{false};
  int corners{0};
  BezierCurve corner[kMaxCorners];
  CurveCheck check[kMaxCorners];
};

bool make_target(const Path& target, const Limits& limits, const TrajectoryParams& prm, Target& t) {
  const Knots& k = target.knots;
  t.j1 = next_knot(k, 1, k[0], prm.min_segment_length);
  if (t.j1 >= k.size()) return false;
  t.k0 = k[0];
  t.l1 = (k[t.j1] - k[0]).norm();
  t.g = (k[t.j1] - k[0]) / t.l1;
  t.j2 = next_knot(k, t.j1 + 1, k[t.j1], prm.min_segment_length);
  t.has_k2 = t.j2 < k.size();
  t.corners = 0;
  if (!t.has_k2) return true;
  const int last = std::min(last_lambda_try(prm), kMaxCorners - 1);
  if (last < 0 || !corner_may_fit(check_curve(place_corner(k[0], k[t.j1], k[t.j2], lambda_at(prm, last)), limits,
                                              prm.slow_curves),
                                  limits, prm.slow_curves))
    return true;  // no corner of any lambda
  for (int i = 0; i <= last; ++i) {
    const double lambda = lambda_at(prm, i);
    if (!(lambda > 0.0 && lambda < 1.0)) continue;
    const BezierCurve c = place_corner(k[0], k[t.j1], k[t.j2], lambda);
    const CurveCheck kc = check_curve(c, limits, prm.slow_curves);
    if (!kc.feasible) continue;
    t.corner[t.corners] = c;
    t.check[t.corners] = kc;
    ++t.corners;
  }
  return true;
}

double step_time(double t_from, double t_to, int m, int k) {
  return k == m ? t_to : t_from + k * (t_to - t_from) / m;
}

/// Step k: fills chain (Cs, straight, C', the run's end) when feasible, and where the run ends
/// at rest; corner_used = -1 without C'.
bool plan_step(const Trajectory& current, double t_k, const Path& target, const Target& tg, const Limits& limits,
               const TrajectoryParams& prm, SpeedChain& chain, int& corner_used, RunEnd& end) {
  const TrajectoryState s = current.state_at(t_k);
  if (s.v < -prm.rest_speed) return false;                                           // reversing
  if (std::abs(s.v) <= prm.rest_speed && std::abs(s.w) > prm.rest_speed) return false;  // turning in place
  const Knots& k = target.knots;
  const Vec2 x0 = s.position();
  const Vec2 e = unit(s.theta);
  const Vec2 r = tg.k0 - x0;
  const double den = cross2(e, tg.g);
  const bool parallel = std::abs(den) <= 1e-12;
  if (parallel && (std::abs(cross2(tg.g, x0 - tg.k0)) > 1e-9 || e.dot(tg.g) <= 0.0)) return false;
  const double h = parallel ? 0.0 : cross2(r, tg.g) / den;     // X1 = X0 + h e
  const double sigma1 = parallel ? (x0 - tg.k0).dot(tg.g) : cross2(r, e) / den;  // X1 along the line
  if (!parallel && !(h > prm.min_segment_length)) return false;  // the line is not ahead
  const bool with_corner = tg.has_k2 && tg.corners > 0;
  const int n = with_corner ? tg.corners : 1;
  for (int c = 0; c < n; ++c) {
    const Vec2 c0 = with_corner ? tg.corner[c].x0 : k[tg.j1];  // where the straight after Cs ends
    const double avail = (c0 - tg.k0).dot(tg.g) - sigma1;
    if (!(avail > prm.min_segment_length)) continue;
    chain.clear();
    if (parallel) {
      chain.add_straight(x0, c0);
    } else {
      const Vec2 x1 = x0 + e * h;
      const BezierCurve cs(x0, x1, x1 + tg.g * std::min(h, avail));
      const CurveCheck ks = check_curve(cs, limits, prm.slow_curves);
      if (!ks.feasible) continue;
      chain.add_curve(cs, ks);
      chain.add_straight(cs.x2, c0);
    }
    const double v = std::max(s.v, 0.0);
    if (with_corner) {
      chain.add_curve(tg.corner[c], tg.check[c]);
      if (plan_run_end(chain, tg.corner[c].x2, k, tg.j1, tg.j2, v, limits, prm, end)) {
        corner_used = c;
        return true;
      }
    } else if (chain.plan(v, 0.0, limits, prm.joint_dw)) {
      corner_used = -1;
      end = {tg.j1, heading_of(tg.g)};
      return true;
    }
  }
  return false;
}

bool valid_transition_input(const Trajectory& current, double t_from, double t_to, int m, const Path& target,
                            const Limits& limits, const TrajectoryParams& prm) {
  return valid_limits(limits) && valid_params(prm) && valid_knots(target.knots) && std::isfinite(t_from) &&
         std::isfinite(t_to) && t_to > t_from && m >= 1 && m <= 100000 &&
         t_from >= current.start_time() - 1e-9;
}

/// The first feasible step of the transition onto `target` (latest first), into out.
BuildStatus transition_onto(const Trajectory& current, double t_from, double t_to, int m, const Path& target,
                            const Target& tg, const Limits& limits, const TrajectoryParams& params,
                            Trajectory& out, double& t_switch) {
  SpeedChain chain;
  for (int k = m; k >= 1; --k) {
    const double t_k = step_time(t_from, t_to, m, k);
    int corner = -1;
    RunEnd end;
    if (!plan_step(current, t_k, target, tg, limits, params, chain, corner, end)) continue;
    const Knots& kn = target.knots;
    const TrajectoryState s0 = current.state_at(t_from);
    out.reset(s0);
    out.set_knots(kn);
    out.set_heading_change(std::abs(wrap_angle(heading_of(tg.g) - s0.theta)));
    out.append_portion(current, t_from, t_k);
    append_run(out, chain, kn, end, limits, params);
    out.finish(params.dt);
    t_switch = t_k;
    return (tg.has_k2 && corner < 0) ? BuildStatus::stop_at_knot : BuildStatus::ok;
  }
  return BuildStatus::no_switch;
}

}  // namespace

bool transition_step_feasible(const Trajectory& current, double t_from, double t_to, int m, int k,
                              const Path& target, const Limits& limits, const TrajectoryParams& params) {
  if (!valid_transition_input(current, t_from, t_to, m, target, limits, params) || k < 1 || k > m) return false;
  Target tg;
  if (!make_target(target, limits, params, tg)) return false;
  SpeedChain chain;
  int corner = -1;
  RunEnd end;
  return plan_step(current, step_time(t_from, t_to, m, k), target, tg, limits, params, chain, corner, end);
}

BuildStatus build_transition(const Trajectory& current, double t_from, double t_to, int m, const Path& target,
                             const Limits& limits, const TrajectoryParams& params, Trajectory& out,
                             double& t_switch) {
  if (&current == &out || !valid_transition_input(current, t_from, t_to, m, target, limits, params))
    return BuildStatus::invalid_input;
  Target tg;
  if (!make_target(target, limits, params, tg)) return BuildStatus::invalid_input;
  if (params.skip_tight_knots && tg.has_k2 && tg.corners == 0) {
    // Aim past K1' (and the knots too close before it), and past the next while no corner fits
    // there either. Stopping at K1' to turn is the fallback.
    Path past{target.knots};
    Target tp;
    std::size_t j1 = tg.j1;
    bool made = true;
    do {
      past.knots.erase(past.knots.begin() + 1, past.knots.begin() + static_cast<std::ptrdiff_t>(j1) + 1);
      made = make_target(past, limits, params, tp);
      j1 = tp.j1;
    } while (made && tp.has_k2 && tp.corners == 0);
    if (made && transition_onto(current, t_from, t_to, m, past, tp, limits, params, out, t_switch) == BuildStatus::ok)
      return BuildStatus::ok;
  }
  return transition_onto(current, t_from, t_to, m, target, tg, limits, params, out, t_switch);
}

}  // namespace ramp::planner
