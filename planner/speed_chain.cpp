#include "planner/speed_chain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ramp::planner {

namespace {
constexpr double kSpeedTol = 1e-9;  // relative slack on the start and end speeds
constexpr double kMinLength = 1e-9;  // straights shorter than this are dropped [m]
}  // namespace

double SpeedChain::piece_vmax(const Piece& p, const Limits& lim) {
  // A straight's speed is capped by v_max in the forward pass; an arc also by w_max R.
  return p.kind == Kind::arc ? lim.w / std::abs(p.curvature) : std::numeric_limits<double>::infinity();
}

double SpeedChain::piece_curvature(const Piece& p, bool end) {
  if (p.kind == Kind::arc) return p.curvature;
  if (p.kind == Kind::straight) return 0.0;
  return p.bezier.curvature(end ? 1.0 : 0.0);
}

bool SpeedChain::add_straight(const Vec2& a, const Vec2& b) {
  if (n_ == kMaxPieces) return false;
  Piece& p = p_[n_++];
  p.kind = Kind::straight;
  p.a = a;
  const Vec2 d = b - a;
  p.length = d.norm();
  if (p.length <= kMinLength) p.length = 0.0;  // rounding between touching pieces: no direction
  p.dir = p.length > 0.0 ? Vec2(d / p.length) : Vec2(1.0, 0.0);
  return true;
}

bool SpeedChain::add_curve(const BezierCurve& c, const CurveCheck& k) {
  if (n_ == kMaxPieces) return false;
  Piece& p = p_[n_++];
  p.kind = Kind::curve;
  p.bezier = c;
  p.check = k;
  p.s0 = c.speed_factor(0.0);
  p.s1 = c.speed_factor(1.0);
  return true;
}

bool SpeedChain::add_arc(const Vec2& a, double heading, double curvature, double length) {
  if (n_ == kMaxPieces || !(curvature != 0.0)) return false;
  Piece& p = p_[n_++];
  p.kind = Kind::arc;
  p.a = a;
  p.heading = heading;
  p.curvature = curvature;
  p.length = length > kMinLength ? length : 0.0;
  return true;
}

bool SpeedChain::plan(double v_start, double v_end, const Limits& lim, double joint_dw) {
  if (n_ == 0) return false;
  double joint[kMaxPieces + 1];  // fastest speed at each inner joint (joint_dw) [m/s]
  std::fill(joint, joint + n_ + 1, std::numeric_limits<double>::infinity());
  if (joint_dw > 0.0) {
    // Between the last piece before joint i and the first after it that have a length: the
    // empty ones between pass the speed on, so their joints take the same bound.
    for (int i = 1; i < n_; ++i) {
      int before = i - 1, after = i;
      while (before >= 0 && empty(p_[before])) --before;
      while (after < n_ && empty(p_[after])) ++after;
      if (before < 0 || after >= n_) continue;
      const double jump = std::abs(piece_curvature(p_[after], false) - piece_curvature(p_[before], true));
      if (jump > 1e-9) joint[i] = joint_dw / jump;
    }
  }
  double cap[kMaxPieces + 1];  // fastest entry speed of each piece [m/s]
  cap[n_] = v_end;
  for (int i = n_ - 1; i >= 0; --i) {
    const Piece& p = p_[i];
    if (p.kind != Kind::curve) {
      cap[i] = std::min(piece_vmax(p, lim), std::sqrt(cap[i + 1] * cap[i + 1] + 2.0 * lim.a * p.length));
    } else {
      const double ud_out = std::min(p.check.ud_max, cap[i + 1] / p.s1);
      cap[i] = p.s0 * std::min(p.check.ud_max, std::sqrt(ud_out * ud_out + 2.0 * p.check.udd_max));
    }
    cap[i] = std::min(cap[i], joint[i]);
  }
  if (v_start < 0.0 || v_start > cap[0] * (1.0 + kSpeedTol)) return false;
  double v = std::min(v_start, cap[0]);
  speed_[0] = v_start;
  for (int i = 0; i < n_; ++i) {
    const Piece& p = p_[i];
    double out;
    if (p.kind != Kind::curve) {
      out = std::min({cap[i + 1], lim.v, piece_vmax(p, lim), std::sqrt(v * v + 2.0 * lim.a * p.length)});
    } else {
      const double ud = v / p.s0;
      out = p.s1 * std::min({cap[i + 1] / p.s1, p.check.ud_max, std::sqrt(ud * ud + 2.0 * p.check.udd_max)});
    }
    speed_[i + 1] = v = out;
  }
  return std::abs(v - v_end) <= kSpeedTol * (1.0 + v_end);
}

void SpeedChain::append_to(Trajectory& out, const Limits& lim) const {
  Profile1D prof;
  for (int i = 0; i < n_; ++i) {
    const Piece& p = p_[i];
    if (p.kind != Kind::curve) {
      if (!(p.length > 0.0)) continue;
      const double vmax = std::min(lim.v, piece_vmax(p, lim));
      const ProfileInput in{0.0, speed_[i], p.length, std::min(speed_[i + 1], vmax), vmax, lim.a};
      compute_profile(in, prof);
      if (p.kind == Kind::arc) out.add_arc(p.a, p.heading, p.curvature, prof);
      else out.add_straight(p.a, p.dir, prof);
    } else {
      u_profile(p.check, speed_[i] / p.s0, speed_[i + 1] / p.s1, prof);
      out.add_bezier(p.bezier, prof);
    }
  }
}

}  // namespace ramp::planner
