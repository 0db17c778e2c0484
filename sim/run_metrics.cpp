#include "sim/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::sim {

void RunMetrics::add(const BodyKinematics& prev, const BodyKinematics& now, double dt, bool touching, bool paused) {
  path_length += std::hypot(now.pose.x - prev.pose.x, now.pose.y - prev.pose.y);
  turned += std::abs(wrap_angle(now.pose.theta - prev.pose.theta));
  max_speed = std::max(max_speed, std::abs(now.v));
  max_w = std::max(max_w, std::abs(now.w));
  const double acc = std::abs(now.v - prev.v) / dt;
  max_accel = std::max(max_accel, acc);
  max_alpha = std::max(max_alpha, std::abs(now.w - prev.w) / dt);
  sum_abs_accel += acc;
  ++accel_samples;
  if (!touching) max_lateral = std::max(max_lateral, std::abs(now.lateral));
  const bool turning = std::abs(now.w) > kTurnInPlaceW && std::abs(now.v) < kTurnInPlaceV;
  if (turning && !rotating) {
    ++rotations;
    if (has_driven && !paused) ++rotations_after_start;
  }
  rotating = turning;
  const bool moving = std::abs(now.v) >= kTurnInPlaceV;
  has_driven = has_driven || moving;
  if (paused) paused_time += dt;
  else if (turning) time_turning += dt;
  else if (moving && std::abs(now.w) > kTurnInPlaceW && std::abs(now.v) < kSlowFraction * v_max) time_curving += dt;
  else if (moving) time_driving += dt;
  else time_standing += dt;
}

void RunMetrics::to_summary(RunSummary& s) const {
  s.path_length = path_length;
  s.min_clearance = min_clearance;
  s.rotations_in_place = rotations;
  s.rotations_after_start = rotations_after_start;
  s.time_driving = time_driving;
  s.time_turning = time_turning;
  s.time_curving = time_curving;
  s.time_standing = time_standing;
  s.imminent_collision_time = paused_time;
  s.max_speed = max_speed;
  s.max_angular_speed = max_w;
  s.max_accel = max_accel;
  s.max_angular_accel = max_alpha;
  s.max_lateral_speed = max_lateral;
  s.mean_abs_accel = accel_samples ? sum_abs_accel / accel_samples : 0.0;
  s.turn_per_metre = path_length > 1e-9 ? turned / path_length : 0.0;
}

}  // namespace ramp::sim
