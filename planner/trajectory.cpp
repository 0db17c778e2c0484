#include "planner/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::planner {

const char* to_string(SegmentType t) {
  switch (t) {
    case SegmentType::straight: return "straight";
    case SegmentType::rotate: return "rotate";
    case SegmentType::bezier: return "bezier";
    case SegmentType::arc: return "arc";
  }
  return "?";
}

namespace {
/// wrap_angle for angles within a few turns of (-pi, pi], without fmod.
double wrap_near(double a) {
  for (int i = 0; i < 4 && a > kPi; ++i) a -= 2.0 * kPi;
  for (int i = 0; i < 4 && a <= -kPi; ++i) a += 2.0 * kPi;
  return (a > kPi || a <= -kPi) ? wrap_angle(a) : a;
}
}  // namespace

TrajectoryState Segment::state_at(double t) const {
  TrajectoryState s;
  int phase = 0;
  eval(t, phase, s);
  return s;
}

void Segment::eval(double t, int& phase, TrajectoryState& s) const {
  t = std::clamp(t, t_begin, t_end);
  const ProfileSample q = profile.sample(t - t_ref, phase);
  switch (type) {
    case SegmentType::straight:
      s.x = origin.x() + dir.x() * q.p;
      s.y = origin.y() + dir.y() * q.p;
      s.theta = theta0;
      s.v = q.v;
      s.w = 0.0;
      s.a = q.a;
      s.alpha = 0.0;
      break;
    case SegmentType::rotate:
      s.x = origin.x();
      s.y = origin.y();
      s.theta = wrap_near(theta0 + q.p);
      s.v = 0.0;
      s.w = q.v;
      s.a = 0.0;
      s.alpha = q.a;
      break;
    case SegmentType::bezier:
      s = curve.state(std::clamp(q.p, 0.0, 1.0), q.v, q.a);
      break;
    case SegmentType::arc: {
      const double th = theta0 + curvature * q.p;
      s.x = origin.x() + std::sin(th) / curvature;
      s.y = origin.y() - std::cos(th) / curvature;
      s.theta = wrap_near(th);
      s.v = q.v;
      s.w = curvature * q.v;
      s.a = q.a;
      s.alpha = curvature * q.a;
      break;
    }
  }
  s.t = t;
}

void Segment::eval_position(double t, int& phase, TrajectoryState& s) const {
  t = std::clamp(t, t_begin, t_end);
  const ProfileSample q = profile.sample(t - t_ref, phase);
  switch (type) {
    case SegmentType::straight:
      s.x = origin.x() + dir.x() * q.p;
      s.y = origin.y() + dir.y() * q.p;
      break;
    case SegmentType::rotate:
      s.x = origin.x();
      s.y = origin.y();
      break;
    case SegmentType::bezier: {
      const Vec2 p = curve.position(std::clamp(q.p, 0.0, 1.0));
      s.x = p.x();
      s.y = p.y();
      break;
    }
    case SegmentType::arc: {
      const double th = theta0 + curvature * q.p;
      s.x = origin.x() + std::sin(th) / curvature;
      s.y = origin.y() - std::cos(th) / curvature;
      break;
    }
  }
}

void Trajectory::reset(const TrajectoryState& start) {
  start_ = start;
  end_time_ = start.t;
  nonholonomic_end_ = start.t;
  heading_change_ = 0.0;
  segments_.clear();
  samples_.clear();
  last_k_ = -1;
  next_k_ = 0;
  complete_ = true;
  knots_.clear();
}

Segment& Trajectory::push(SegmentType type, double duration) {
  segments_.emplace_back();
  Segment& s = segments_.back();
  s.type = type;
  s.t_begin = s.t_ref = end_time_;
  s.t_end = end_time_ + duration;
  end_time_ = s.t_end;
  return s;
}

void Trajectory::add_straight(const Vec2& from, const Vec2& dir, const Profile1D& p) {
  Segment& s = push(SegmentType::straight, p.duration());
  s.origin = from;
  s.dir = dir;
  s.theta0 = std::atan2(dir.y(), dir.x());
  s.profile = p;
}

void Trajectory::add_rotation(const Vec2& at, double theta0, const Profile1D& q) {
  Segment& s = push(SegmentType::rotate, q.duration());
  s.origin = at;
  s.theta0 = theta0;
  s.profile = q;
}

void Trajectory::add_bezier(const BezierCurve& c, const Profile1D& u) {
  Segment& s = push(SegmentType::bezier, u.duration());
  s.curve = c;
  s.profile = u;
  nonholonomic_end_ = s.t_end;
}

void Trajectory::add_arc(const Vec2& from, double theta0, double curvature, const Profile1D& p) {
  Segment& s = push(SegmentType::arc, p.duration());
  // The centre, a radius to the left of the heading (to the right when curvature < 0).
  s.origin = from + Vec2(-std::sin(theta0), std::cos(theta0)) / curvature;
  s.theta0 = theta0;
  s.curvature = curvature;
  s.profile = p;
}

void Trajectory::append_portion(const Trajectory& src, double t_a, double t_b) {
  for (const Segment& g : src.segments_) {
    if (g.t_end <= t_a || g.t_begin >= t_b) continue;
    segments_.push_back(g);
    Segment& s = segments_.back();
    s.t_begin = std::max(g.t_begin, t_a);
    s.t_end = std::min(g.t_end, t_b);
    end_time_ = s.t_end;
    if (s.type == SegmentType::bezier) nonholonomic_end_ = s.t_end;
  }
  if (end_time_ < t_b) {  // src ended: hold its last state
    const TrajectoryState e = src.state_at(t_b);
    Profile1D hold;
    hold.reset(0.0, 0.0);
    Segment& s = push(SegmentType::rotate, t_b - end_time_);
    s.origin = e.position();
    s.theta0 = e.theta;
    s.profile = hold;
  }
}

TrajectoryState Trajectory::state_at(double t) const {
  if (segments_.empty()) {
    TrajectoryState s = start_;
    s.a = s.alpha = 0.0;
    return s;
  }
  t = std::clamp(t, start_.t, end_time_);
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double tt, const Segment& s) { return tt < s.t_end; });
  if (it == segments_.end()) --it;
  return it->state_at(t);
}

void Trajectory::finish(double dt) {
  dt_ = dt > 0.0 ? dt : 0.1;
  samples_.clear();
  last_k_ = static_cast<long>(std::floor(duration() / dt_ + 1e-9));
  next_k_ = 0;
  seg_ = 0;
  phase_ = 0;
  complete_ = false;
  make_room();
}

void Trajectory::eval_sample(long k, std::size_t& seg, int& phase, bool positions_only, TrajectoryState& out) const {
  const double t = start_.t + static_cast<double>(k) * dt_;
  if (segments_.empty()) {
    out = state_at(t);
    return;
  }
  while (seg + 1 < segments_.size() && t >= segments_[seg].t_end) {  // as state_at at joints
    ++seg;
    phase = 0;
  }
  if (positions_only) segments_[seg].eval_position(t, phase, out);
  else segments_[seg].eval(t, phase, out);
}

void Trajectory::make_room() const {
  // Room for all the samples, so that computing more moves none (a copy has only what it holds).
  if (!complete_ && samples_.capacity() < static_cast<std::size_t>(last_k_) + 2)
    samples_.reserve(static_cast<std::size_t>(last_k_) + 2);
}

bool Trajectory::sample_next() const {
  if (complete_) return false;
  make_room();
  if (next_k_ <= last_k_) {
    samples_.emplace_back();
    eval_sample(next_k_++, seg_, phase_, false, samples_.back());
    return true;
  }
  complete_ = true;
  if (start_.t + static_cast<double>(last_k_) * dt_ < end_time_ - 1e-9 * (1.0 + std::abs(end_time_))) {
    samples_.push_back(state_at(end_time_));
    return true;
  }
  return false;
}

double Trajectory::next_sample_time() const {
  return next_k_ <= last_k_ ? start_.t + static_cast<double>(next_k_) * dt_ : end_time_;
}

void Trajectory::sample_until(double t_b) const {
  while (!complete_ && next_sample_time() <= t_b) sample_next();
}

std::size_t Trajectory::index_at(double t_a) const {
  const auto lo = std::lower_bound(samples_.begin(), samples_.end(), t_a,
                                   [](const TrajectoryState& s, double t) { return s.t < t; });
  return static_cast<std::size_t>(lo - samples_.begin());
}

void Trajectory::translate(const Vec2& d) {
  start_.x += d.x();
  start_.y += d.y();
  for (Segment& s : segments_) {
    s.origin += d;
    s.curve.x0 += d;  // A, B, C, D are differences of control points: unchanged
    s.curve.x1 += d;
    s.curve.x2 += d;
  }
  for (Vec2& k : knots_) k += d;
  // The samples taken are re-evaluated, so that they stay exactly state_at; only positions change.
  std::size_t seg = 0;
  int phase = 0;
  for (long k = 0; k < next_k_ && k <= last_k_; ++k)
    eval_sample(k, seg, phase, true, samples_[static_cast<std::size_t>(k)]);
  if (complete_ && samples_.size() > static_cast<std::size_t>(last_k_) + 1) samples_.back() = state_at(end_time_);
}

SampleRange Trajectory::samples_between(double t_a, double t_b) const {
  sample_until(t_b);
  return samples_up_to(index_at(t_a), samples_.size(), t_b);
}

std::size_t Trajectory::first_sample_at(double t_a) const {
  make_room();
  sample_until(t_a);  // then the first at or after t_a is computed, or is the next
  return index_at(t_a);
}

SampleRange Trajectory::samples_up_to(std::size_t first, std::size_t n, double t_b) const {
  make_room();
  while (samples_.size() < first + n && !complete_ && next_sample_time() <= t_b) sample_next();
  // Of samples [first, first + n) those there are, cut at t_b.
  const auto lo = samples_.begin() + static_cast<long>(std::min(first, samples_.size()));
  const auto hi = std::upper_bound(lo, samples_.begin() + static_cast<long>(std::min(first + n, samples_.size())),
                                   t_b, [](double t, const TrajectoryState& s) { return t < s.t; });
  const TrajectoryState* base = samples_.data();
  return {base + (lo - samples_.begin()), base + (hi - samples_.begin())};
}

}  // namespace ramp::planner
