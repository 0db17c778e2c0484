#pragma once
// Property checks of a Trajectory for the tests: every problem found, as text (empty when none);
// the builders' tests' start states and random paths.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "planner/rng.hpp"
#include "planner/trajectory_builder.hpp"

namespace ramp::planner::test {

inline TrajectoryState state(double t, double x, double y, double theta, double v = 0.0, double w = 0.0) {
  TrajectoryState s;
  s.t = t;
  s.x = x;
  s.y = y;
  s.theta = theta;
  s.v = v;
  s.w = w;
  return s;
}

/// Random path from `start` with 1..max_more more knots in the paper's 3.5 m square, >= 0.33 m apart.
inline Path random_path(Rng& rng, const Vec2& start, int max_more = 5) {
  Path p;
  p.knots.push_back(start);
  const int n = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(max_more)));
  while (static_cast<int>(p.knots.size()) <= n) {
    const Vec2 k(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    if ((k - p.knots.back()).norm() >= 0.33) p.knots.push_back(k);
  }
  return p;
}

struct CheckOptions {
  double heading_jump{1e-9};   ///< allowed heading jump at joints outside the non-holonomic portion [rad]
  bool expect_rest_at_end{true};
  Vec2 goal{0.0, 0.0};
  bool check_goal{false};
  bool nonholonomic_strict{true};  ///< no rotation, no stop in (t_nh_begin, nonholonomic_end]
  double nh_begin{-INFINITY};      ///< start of the portion checked strictly [s]
  int max_curves{3};               ///< more Bezier curves than this is an error (curve_every_knot: any number)
};

/// The checks of a hybrid build toward `goal` that returned `st`: it ends at rest at the goal,
/// heading jumps only within the builder's tolerance, and the non-holonomic part is strict
/// (no stop, no turn in place) when the build needed neither; at most max_curves curves.
inline CheckOptions hybrid_build_options(const Vec2& goal, BuildStatus st, const TrajectoryParams& prm,
                                         int max_curves = 3) {
  CheckOptions o;
  o.check_goal = true;
  o.goal = goal;
  o.heading_jump = prm.heading_tolerance + 1e-9;
  o.nonholonomic_strict = st == BuildStatus::ok;
  o.max_curves = max_curves;
  return o;
}

inline std::string check_trajectory(const Trajectory& tr, const Limits& lim, const CheckOptions& opt) {
  std::ostringstream err;
  err << std::setprecision(17);
  const auto& seg = tr.segments();
  const double t0 = tr.start_time(), t1 = tr.end_time(), nh = tr.nonholonomic_end_time();
  const double nh_begin = std::max(opt.nh_begin, t0);
  if (!seg.empty()) {
    if (seg.front().t_begin != t0) err << " first segment starts at " << seg.front().t_begin << ";";
    if (seg.back().t_end != t1) err << " last segment ends at " << seg.back().t_end << ";";
  }
  int beziers = 0;
  double last_curve_end = t0;
  for (std::size_t i = 0; i < seg.size(); ++i) {
    const Segment& s = seg[i];
    if (!(s.t_end >= s.t_begin)) err << " segment " << i << " runs backwards;";
    if (s.type == SegmentType::bezier) {
      ++beziers;
      last_curve_end = s.t_end;
    }
    // Inside the strict portion: no rotation in place.
    if (opt.nonholonomic_strict && s.type == SegmentType::rotate && s.t_end > nh_begin + 1e-12 &&
        s.t_begin < nh - 1e-12 && s.duration() > 0.0)
      err << " rotation in place in the non-holonomic portion at " << s.t_begin << ";";
    if (i + 1 < seg.size()) {
      const Segment& n = seg[i + 1];
      if (n.t_begin != s.t_end) err << " gap in time after segment " << i << ";";
      const TrajectoryState a = s.state_at(s.t_end), b = n.state_at(n.t_begin);
      const double dp = std::hypot(a.x - b.x, a.y - b.y);
      const double dth = std::abs(wrap_angle(a.theta - b.theta));
      const double allowed = (s.t_end > nh_begin && s.t_end <= nh + 1e-12) ? 1e-9 : opt.heading_jump;
      if (dp > 1e-9) err << " position jump " << dp << " at joint " << i << " t=" << s.t_end << ";";
      if (dth > allowed) err << " heading jump " << dth << " at joint " << i << " t=" << s.t_end << ";";
      if (std::abs(a.v - b.v) > 1e-9) err << " speed jump " << a.v << " -> " << b.v << " at joint " << i << ";";
    }
  }
  if (nh != last_curve_end) err << " nonholonomic end " << nh << " is not the last curve's end " << last_curve_end << ";";
  // Dense sampling of every segment.
  double min_v_nh = INFINITY;
  for (std::size_t i = 0; i < seg.size(); ++i) {
    const Segment& s = seg[i];
    const int n = 40;
    for (int j = 0; j <= n; ++j) {
      const double t = s.t_begin + s.duration() * j / n;
      const TrajectoryState st = s.state_at(t);
      if (!std::isfinite(st.x) || !std::isfinite(st.y) || !std::isfinite(st.theta) || !std::isfinite(st.v) ||
          !std::isfinite(st.w) || !std::isfinite(st.a) || !std::isfinite(st.alpha)) {
        err << " NaN at " << t << ";";
        break;
      }
      if (std::abs(st.v) > lim.v * (1 + 1e-9)) err << " |v| " << st.v << " at " << t << ";";
      if (std::abs(st.w) > lim.w * (1 + 1e-9)) err << " |w| " << st.w << " at " << t << ";";
      if (std::abs(st.a) > lim.a * (1 + 1e-9)) err << " |a| " << st.a << " at " << t << ";";
      if (s.type == SegmentType::rotate && std::abs(st.alpha) > lim.alpha * (1 + 1e-9))
        err << " |alpha| " << st.alpha << " at " << t << ";";
      if ((s.type == SegmentType::bezier || s.type == SegmentType::arc) && st.v > 1e-9 &&
          std::abs(st.w) * lim.min_radius > st.v * (1 + 1e-9))
        err << " radius " << st.v / std::abs(st.w) << " below min at " << t << ";";
      if (s.type == SegmentType::rotate && std::abs(st.v) > 0.0) err << " moving while rotating;";
      // (The end of the trajectory, at rest at the goal, may be the end of a curve.)
      if (opt.nonholonomic_strict && t > nh_begin + 1e-9 && t <= nh && t < t1) min_v_nh = std::min(min_v_nh, st.v);
      // Eq. 1 from central differences of x, y (away from the segment's ends).
      const double h = 1e-6;
      if (t - h > s.t_begin && t + h < s.t_end) {
        const TrajectoryState m = s.state_at(t - h), p = s.state_at(t + h);
        const double xd = (p.x - m.x) / (2 * h), yd = (p.y - m.y) / (2 * h);
        const double side = -xd * std::sin(st.theta) + yd * std::cos(st.theta);
        const double along = xd * std::cos(st.theta) + yd * std::sin(st.theta);
        if (std::abs(side) > 1e-7) err << " sideways velocity " << side << " at " << t << ";";
        if (std::abs(along - st.v) > 1e-6) err << " speed " << st.v << " vs finite difference " << along << ";";
      }
    }
  }
  if (opt.nonholonomic_strict && nh > nh_begin && !(min_v_nh > 0.0))
    err << " stops in the non-holonomic portion (min speed " << min_v_nh << ");";
  // Samples: on the grid, exact, end included.
  const auto& sm = tr.samples();
  if (sm.empty() || sm.front().t != t0 || sm.back().t != t1) err << " samples do not span the trajectory;";
  for (std::size_t i = 0; i < sm.size(); ++i) {
    if (i + 1 < sm.size() && sm[i + 1].t > sm[i].t + tr.sample_step() * (1 + 1e-9)) err << " sample gap at " << i << ";";
    const TrajectoryState e = tr.state_at(sm[i].t);
    if (e.x != sm[i].x || e.y != sm[i].y || e.v != sm[i].v) err << " sample " << i << " differs from state_at;";
  }
  const TrajectoryState end = tr.end_state();
  if (opt.expect_rest_at_end && (std::abs(end.v) > 1e-9 || std::abs(end.w) > 1e-9)) err << " not at rest at the end;";
  if (opt.check_goal && std::hypot(end.x - opt.goal.x(), end.y - opt.goal.y()) > 1e-9)
    err << " ends at (" << end.x << "," << end.y << ") not at the goal;";
  if (beziers > opt.max_curves) err << " " << beziers << " curves;";
  return err.str();
}

}  // namespace ramp::planner::test
