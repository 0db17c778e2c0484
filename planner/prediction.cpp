#include "planner/prediction.hpp"

#include <cmath>

namespace ramp::planner {

namespace {
/// Of dt seconds past the sensing, how many a global rotation spends on its arc [s].
double on_arc(double dt, double turn_time) { return turn_time > 0.0 && dt > turn_time ? turn_time : dt; }
}  // namespace

CentreBox centre_box(const Vec2& region, double margin, const Footprint& footprint) {
  CentreBox b;
  if (!std::isfinite(margin)) return b;
  double inner = footprint.radius;  // a circle's; a polygon's nearest edge is closer
  const std::size_t n = footprint.vertices.size();
  for (std::size_t i = 0; !footprint.circle && i < n; ++i) {
    const Vec2 a = footprint.vertices[i], e = footprint.vertices[(i + 1) % n] - a;
    if (e.norm() > 0.0) inner = std::min(inner, std::abs(a.x() * e.y() - a.y() * e.x()) / e.norm());
  }
  b.lo = Vec2(-margin + inner, -margin + inner);
  b.hi = region + Vec2(margin - inner, margin - inner);
  const Vec2 mid = 0.5 * (b.lo + b.hi);  // a body larger than the world: its middle
  b.lo = b.lo.cwiseMin(mid);
  b.hi = b.hi.cwiseMax(mid);
  return b;
}

Prediction::Prediction(const BodyState& s, const PredictionParams& p, const CentreBox& box)
    : t0_(s.t), x0_(s.pose.x), y0_(s.pose.y), th0_(s.pose.theta), v_(s.v), w_(s.w), horizon_(p.horizon),
      turn_time_(p.turn_time > 0.0 ? p.turn_time : 0.0), box_(p.edges ? box : CentreBox{}) {
  if (std::abs(s.v) < p.v_eps) motion_ = Motion::standing;
  else if (std::abs(s.w) < p.w_eps) motion_ = Motion::translation;
  else motion_ = Motion::rotation;
}

Vec2 Prediction::centre_at(double t) const {
  const double dt = t > t0_ ? t - t0_ : 0.0;
  switch (motion_) {
    case Motion::standing: return {x0_, y0_};
    case Motion::translation: return confined({x0_ + v_ * dt * std::cos(th0_), y0_ + v_ * dt * std::sin(th0_)});
    case Motion::rotation: {
      const double r = v_ / w_;
      const double arc = on_arc(dt, turn_time_);
      const double th = th0_ + w_ * arc;
      const double straight = dt - arc;  // then along the heading th
      return confined({x0_ + r * (std::sin(th) - std::sin(th0_)) + v_ * straight * std::cos(th),
                       y0_ - r * (std::cos(th) - std::cos(th0_)) + v_ * straight * std::sin(th)});
    }
  }
  return {x0_, y0_};
}

Pose Prediction::at(double t) const {
  const double dt = t > t0_ ? t - t0_ : 0.0;
  const Vec2 c = centre_at(t);
  if (motion_ == Motion::translation) return {c.x(), c.y(), th0_};
  return {c.x(), c.y(), wrap_angle(th0_ + w_ * on_arc(dt, turn_time_))};
}

std::vector<Vec2> predicted_centres(const Prediction& p, double t, double horizon, double step) {
  std::vector<Vec2> pts;
  for (double dt = 0.0; dt <= horizon + 1e-9; dt += step) {
    const Pose q = p.at(t + dt);
    pts.emplace_back(q.x, q.y);
  }
  return pts;
}

}  // namespace ramp::planner
