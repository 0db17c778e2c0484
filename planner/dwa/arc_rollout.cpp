#include "planner/dwa/arc_rollout.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::planner {

namespace {
constexpr int kBrakeSteps = 8;         ///< pieces of the braking manoeuvre, each taken as an arc
constexpr double kStraightRate = 1e-6;  ///< a rollout turning slower is a straight line [rad/s]
}  // namespace

Pose arc_pose(const Pose& p, const Twist& c, double t) {
  // The chord of the arc: length v t sin(h) / h, at half the heading change h = w t / 2 from
  // the start heading; exact, and well-conditioned as w goes to 0.
  const double h = 0.5 * c.w * t;
  const double sinc = std::abs(h) < 1e-6 ? 1.0 - h * h / 6.0 : std::sin(h) / h;
  const double chord = c.v * t * sinc;
  return {p.x + chord * std::cos(p.theta + h), p.y + chord * std::sin(p.theta + h), wrap_angle(p.theta + 2.0 * h)};
}

Pose braking_pose(const Pose& p, const Twist& c, const Limits& limits) {
  // v and w fall linearly to zero, each at its own rate; piecewise, each piece at its mean
  // velocities (exact for the distance and the angle turned).
  const double tv = std::abs(c.v) / limits.a, tw = std::abs(c.w) / limits.alpha;
  const double T = std::max(tv, tw);
  if (!(T > 0.0)) return p;
  const auto speed_at = [](double x0, double rate, double t) {
    const double m = std::max(0.0, std::abs(x0) - rate * t);
    return std::copysign(m, x0);
  };
  const auto mean_over = [&](double x0, double rate, double t0, double t1) {
    // mean of the linear fall over [t0, t1], zero once it has stopped
    const double stop = std::abs(x0) / rate;
    if (t0 >= stop) return 0.0;
    const double te = std::min(t1, stop);
    return 0.5 * (speed_at(x0, rate, t0) + speed_at(x0, rate, te)) * (te - t0) / (t1 - t0);
  };
  Pose q = p;
  const double step = T / kBrakeSteps;
  for (int k = 0; k < kBrakeSteps; ++k) {
    const double t0 = k * step, t1 = (k + 1) * step;
    q = arc_pose(q, {mean_over(c.v, limits.a, t0, t1), mean_over(c.w, limits.alpha, t0, t1)}, step);
  }
  return q;
}

void rollout_times(double t0, double dt, int steps, std::vector<double>& out) {
  out.clear();
  for (int k = 0; k <= steps; ++k) out.push_back(t0 + k * dt);
}

void rollout_arc(const Pose& start, double t0, const Twist& c, double dt, int steps, std::vector<TrajectoryState>& out) {
  out.clear();
  // The heading's unit vector turned by w dt per sample (one sine and cosine per rollout); the
  // position on the circle from it, or on the line when the arc is that close to straight.
  const bool straight = std::abs(c.w) < kStraightRate;
  const double radius = straight ? 0.0 : c.v / c.w;
  const double c0 = std::cos(start.theta), s0 = std::sin(start.theta);
  const double cd = std::cos(c.w * dt), sd = std::sin(c.w * dt);
  double ck = c0, sk = s0;
  TrajectoryState s;
  s.v = c.v;
  s.w = c.w;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    s.t = t0 + t;
    s.x = straight ? start.x + c.v * t * c0 : start.x + radius * (sk - s0);
    s.y = straight ? start.y + c.v * t * s0 : start.y - radius * (ck - c0);
    s.theta = wrap_angle(start.theta + c.w * t);
    out.push_back(s);
    const double cn = ck * cd - sk * sd;
    sk = sk * cd + ck * sd;
    ck = cn;
  }
}

}  // namespace ramp::planner
