#include "sim/odometry.hpp"

#include <cmath>

namespace ramp::sim {

Odometry::Odometry(const Pose& start, const std::array<double, 2>& growth, Rng rng) : growth_(growth), rng_(rng) {
  state_.pose = start;
  truth_ = start;
}

void Odometry::update(const Pose& before, const Pose& after, double v, double w, double t, double dt) {
  state_.t = t;
  truth_ = after;
  if (growth_[0] == 0.0 && growth_[1] == 0.0) {
    state_.pose = after;
    if (jumped_) {
      const double c = std::cos(turn_), s = std::sin(turn_);
      const double rx = after.x - pivot_.x(), ry = after.y - pivot_.y();
      state_.pose.x = pivot_.x() + shift_.x() + c * rx - s * ry;
      state_.pose.y = pivot_.y() + shift_.y() + s * rx + c * ry;
      state_.pose.theta = wrap_angle(after.theta + turn_);
    }
    state_.v = v;
    state_.w = w;
    return;
  }
  // Encoder increments: distance along the mid-step heading, and the turn.
  const double dth = wrap_angle(after.theta - before.theta);
  const double mid = before.theta + 0.5 * dth;
  const double ds = (after.x - before.x) * std::cos(mid) + (after.y - before.y) * std::sin(mid);
  const double ds_m = ds + growth_[0] * std::sqrt(std::abs(ds)) * rng_.normal();
  const double dth_m = dth + growth_[1] * std::sqrt(std::abs(dth)) * rng_.normal();
  const double mid_o = state_.pose.theta + 0.5 * dth_m;
  state_.pose.x += ds_m * std::cos(mid_o);
  state_.pose.y += ds_m * std::sin(mid_o);
  state_.pose.theta = wrap_angle(state_.pose.theta + dth_m);
  state_.v = ds_m / dt;
  state_.w = dth_m / dt;
}

void Odometry::jump(const Pose& by) {
  // Exact odometry maps the truth through pivot + shift + R(turn) (truth - pivot); a jump
  // re-pivots it at the truth now, so that it lands where the odometry was, moved by `by`.
  pivot_ = Vec2(truth_.x, truth_.y);
  shift_ = Vec2(state_.pose.x + by.x, state_.pose.y + by.y) - pivot_;
  turn_ = wrap_angle(turn_ + by.theta);
  jumped_ = true;
  state_.pose.x += by.x;
  state_.pose.y += by.y;
  state_.pose.theta = wrap_angle(state_.pose.theta + by.theta);
}

}  // namespace ramp::sim
