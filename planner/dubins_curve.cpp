#include "planner/dubins_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ramp::planner {

namespace {

constexpr double kTwoPi = 2.0 * kPi;

/// Angle in [0, 2 pi); within 1e-9 below 2 pi is 0 (a rounded straight-ahead, not a loop).
double mod2pi(double x) {
  const double m = x - kTwoPi * std::floor(x / kTwoPi);
  return m < kTwoPi - 1e-9 ? m : 0.0;
}

/// A word's pieces in units of R; p < 0: the word has no solution.
struct Pieces {
  double t{0.0}, p{-1.0}, q{0.0};
};

/// A straight's squared length: rounding may make a tangency (p = 0) slightly negative.
constexpr double kTangency = -1e-10;

/// The six words in the normalised frame (goal at distance d on +x, headings alpha, beta).
Pieces solve(DubinsCurve::Word w, double d, double alpha, double beta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  const double c_ab = ca * cb + sa * sb;  // cos(alpha - beta)
  Pieces r;
  switch (w) {
    case DubinsCurve::lsl: {
      const double sq = 2.0 + d * d - 2.0 * c_ab + 2.0 * d * (sa - sb);
      if (sq < kTangency) return r;
      const double th = std::atan2(cb - ca, d + sa - sb);
      return {mod2pi(th - alpha), std::sqrt(std::max(sq, 0.0)), mod2pi(beta - th)};
    }
    case DubinsCurve::rsr: {
      const double sq = 2.0 + d * d - 2.0 * c_ab + 2.0 * d * (sb - sa);
      if (sq < kTangency) return r;
      const double th = std::atan2(ca - cb, d - sa + sb);
      return {mod2pi(alpha - th), std::sqrt(std::max(sq, 0.0)), mod2pi(th - beta)};
    }
    case DubinsCurve::rsl: {
      const double sq = d * d - 2.0 + 2.0 * c_ab - 2.0 * d * (sa + sb);
      if (sq < kTangency) return r;
      const double p = std::sqrt(std::max(sq, 0.0));
      const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      return {mod2pi(alpha - th), p, mod2pi(beta - th)};
    }
    case DubinsCurve::lsr: {
      const double sq = d * d - 2.0 + 2.0 * c_ab + 2.0 * d * (sa + sb);
      if (sq < kTangency) return r;
      const double p = std::sqrt(std::max(sq, 0.0));
      const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      return {mod2pi(th - alpha), p, mod2pi(th - beta)};
    }
    case DubinsCurve::rlr: {
      const double c = (6.0 - d * d + 2.0 * c_ab + 2.0 * d * (sa - sb)) / 8.0;
      if (std::abs(c) > 1.0 + 1e-12) return r;
      const double p = kTwoPi - std::acos(std::clamp(c, -1.0, 1.0));
      const double th = std::atan2(ca - cb, d - sa + sb);
      const double t = mod2pi(alpha - th + 0.5 * p);
      return {t, p, mod2pi(alpha - beta - t + p)};
    }
    case DubinsCurve::lrl: {
      const double c = (6.0 - d * d + 2.0 * c_ab - 2.0 * d * (sa - sb)) / 8.0;
      if (std::abs(c) > 1.0 + 1e-12) return r;
      const double p = kTwoPi - std::acos(std::clamp(c, -1.0, 1.0));
      const double th = std::atan2(cb - ca, d + sa - sb);
      const double t = mod2pi(th - alpha + 0.5 * p);
      return {t, p, mod2pi(beta - alpha - t + p)};
    }
  }
  return r;
}

/// The turns of each word's pieces.
constexpr int kTurns[6][3] = {{1, 0, 1}, {-1, 0, -1}, {-1, 0, 1}, {1, 0, -1}, {-1, 1, -1}, {1, -1, 1}};

}  // namespace

DubinsCurve shortest_dubins(const Pose& a, const Pose& b, double radius) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double d = std::hypot(dx, dy) / radius;
  const double th = std::atan2(dy, dx);
  const double alpha = mod2pi(a.theta - th), beta = mod2pi(b.theta - th);
  DubinsCurve best;
  if (d < 1e-9 && std::abs(wrap_angle(a.theta - b.theta)) < 1e-9) {  // the same pose
    best.length[0] = best.length[2] = 0.0;
    best.length[1] = d * radius;
    return best;
  }
  double best_len = std::numeric_limits<double>::infinity();
  for (int w = 0; w < 6; ++w) {
    const Pieces s = solve(static_cast<DubinsCurve::Word>(w), d, alpha, beta);
    if (s.p < 0.0 || !(s.t + s.p + s.q < best_len)) continue;
    best_len = s.t + s.p + s.q;
    best.word = static_cast<DubinsCurve::Word>(w);
    for (int k = 0; k < 3; ++k) best.turn[k] = kTurns[w][k];
    best.length[0] = s.t * radius;
    best.length[1] = s.p * radius;
    best.length[2] = s.q * radius;
  }
  return best;
}

Pose dubins_pose(const Pose& a, const DubinsCurve& curve, double radius, double s) {
  Pose p = a;
  for (int k = 0; k < 3 && s > 0.0; ++k) {
    const double l = std::min(s, curve.length[k]);
    s -= l;
    if (curve.turn[k] == 0) {
      p.x += l * std::cos(p.theta);
      p.y += l * std::sin(p.theta);
    } else {
      const double k_signed = curve.turn[k] / radius;
      const double th1 = p.theta + k_signed * l;
      p.x += (std::sin(th1) - std::sin(p.theta)) / k_signed;
      p.y += (std::cos(p.theta) - std::cos(th1)) / k_signed;
      p.theta = th1;
    }
  }
  p.theta = wrap_angle(p.theta);
  return p;
}

}  // namespace ramp::planner
