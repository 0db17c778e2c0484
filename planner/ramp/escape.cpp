#include "planner/ramp/escape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ramp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A straight drive (curvature 0) or an arc from s, `distance` along (< 0: backwards), into out.
bool drive(const TrajectoryState& s, double distance, double curvature, const EscapeParams& p, Trajectory& out) {
  ProfileInput in;
  in.v0 = s.v;
  in.pt = distance;
  in.vmax = p.limits.v;
  in.amax = p.limits.a;
  Profile1D prof;
  if (compute_profile(in, prof) != ProfileStatus::ok) return false;
  out.reset(s);
  if (curvature == 0.0) out.add_straight(s.position(), Vec2(std::cos(s.theta), std::sin(s.theta)), prof);
  else out.add_arc(s.position(), s.theta, curvature, prof);
  out.finish(p.dt);
  return true;
}

}  // namespace

bool back_off(const TrajectoryState& s, const EscapeParams& p, Trajectory& out) {
  const Vec2 back(-std::cos(s.theta), -std::sin(s.theta));
  double d = p.distance;
  // Largest distance along `back` that keeps the centre in the box.
  for (int i = 0; i < 2; ++i) {
    const double x = s.position()[i];
    if (back[i] > 1e-9) d = std::min(d, (p.box.hi[i] - x) / back[i]);
    else if (back[i] < -1e-9) d = std::min(d, (p.box.lo[i] - x) / back[i]);
  }
  return d >= 0.05 && drive(s, -d, 0.0, p, out);
}

double best_escape(const TrajectoryState& s, double horizon, const EscapeParams& p,
                   const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q, Trajectory& out) {
  // An escape is better when it is hit later; of two that are not hit within the horizon, the
  // one that keeps further from the obstacles (up to the query's clearance cap) is.
  const double cap = std::max(0.0, q.clearance_cap);
  auto score = [&](const Trajectory& traj) {
    CollisionResult r = check_collisions(traj, s.t, s.t + horizon, s.t + horizon, obstacles, q);
    r.clearance = std::min(r.clearance, cap);
    return r;
  };
  CollisionResult best{-kInf, -kInf};
  if (back_off(s, p, out)) best = score(out);
  if (!p.arcs) return best.time;
  const double k = std::min(p.limits.w / p.limits.v, p.limits.min_radius > 0.0 ? 1.0 / p.limits.min_radius : kInf);
  const double curvatures[] = {0.0, 0.5 * k, -0.5 * k, k, -k};
  const int n = p.hybrid ? 5 : 1;
  Trajectory candidate;
  for (const double way : {1.0, -1.0}) {
    for (int i = 0; i < n; ++i) {
      if (way < 0.0 && i == 0) continue;  // backing off straight: back_off's
      if (!drive(s, way * p.distance, curvatures[i], p, candidate)) continue;
      if (std::isfinite(first_collision(candidate, s.t, candidate.end_time(), {}, q))) continue;  // leaves
      const CollisionResult r = score(candidate);
      if (r.time > best.time || (r.time == kInf && best.time == kInf && r.clearance > best.clearance)) {
        best = r;
        std::swap(out, candidate);
      }
    }
  }
  return best.time;
}

}  // namespace ramp::planner
