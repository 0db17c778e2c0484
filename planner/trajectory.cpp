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
  sample(false);
}

void Trajectory::sample(bool positions_only) {
  const double t0 = start_.t, dur = duration();
  const long n = static_cast<long>(std::floor(dur / dt_ + 1e-9));
  const std::size_t had = samples_.size();
  samples_.resize(static_cast<std::size_t>(n) + 2);  // no allocation once the capacity is there
  std::size_t m = 0, i = 0;
  int phase = 0;
  for (long k = 0; k <= n; ++k) {
    const double t = t0 + static_cast<double>(k) * dt_;
    if (segments_.empty()) {
      samples_[m++] = state_at(t);
      continue;
    }
    while (i + 1 < segments_.size() && t >= segments_[i].t_end) {  // as state_at at joints
      ++i;
      phase = 0;
    }
    if (positions_only && m < had) segments_[i].eval_position(t, phase, samples_[m++]);
    else segments_[i].eval(t, phase, samples_[m++]);
  }
  if (t0 + static_cast<double>(n) * dt_ < end_time_ - 1e-9 * (1.0 + std::abs(end_time_)))
    samples_[m++] = state_at(end_time_);
  samples_.resize(m);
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
  // Re-sampled, so samples stay exactly state_at; only positions change.
  if (!samples_.empty()) sample(true);
}

SampleRange Trajectory::samples_between(double t_a, double t_b) const {
  const auto lo = std::lower_bound(samples_.begin(), samples_.end(), t_a,
                                   [](const TrajectoryState& s, double t) { return s.t < t; });
  const auto hi = std::upper_bound(lo, samples_.end(), t_b,
                                   [](double t, const TrajectoryState& s) { return t < s.t; });
  const TrajectoryState* base = samples_.data();
  return {base + (lo - samples_.begin()), base + (hi - samples_.begin())};
}

}  // namespace ramp::planner
