#pragma once
// Quadratic Bezier curves joining two straight segments (paper Sec. II, Eq. 2-8).
//
//   B(u)   = (1-u)^2 X0 + 2u(1-u) X1 + u^2 X2,  u in [0, 1]                        (Eq. 2)
//   B'(u)  = (A u + C, B u + D),  B'' = (A, B)  with the paper's
//   A = 2(X0 - 2X1 + X2), B = 2(Y0 - 2Y1 + Y2), C = 2(X1 - X0), D = 2(Y1 - Y0)
//   velocity  (A u + C) u', (B u + D) u'                                            (Eq. 3)
//   accel.    (A u + C) u'' + A u'^2, (B u + D) u'' + B u'^2                        (Eq. 4)
// The robot's speed along the curve is v = |B'(u)| u' and its turn rate w = (BC - AD) u' / |B'|^2,
// so w = v / R(u) with R = |B'|^3 / |BC - AD|. The radius is smallest at u_r (Eq. 7, clamped to
// [0, 1]) with R_min of Eq. 8.
//
// Feasibility (the paper's test, made explicit): with u'_max = v_max / max(|B'(0)|, |B'(1)|)
// (|B'| is convex in u, so largest at an end: v <= v_max at every point whenever u' <= u'_max;
// the paper's Eq. 6 does this per axis), the curve is feasible when
//   v(u_r) / R_min <= w_max   with v(u_r) = |B'(u_r)| u'_max   (w <= w_max at every point),
//   R_min >= min_radius,
//   u''_max = (a_max - |(A, B)| u'_max^2) / max|B'| > 0          (|dv/dt| <= a_max at every point).
//
// Control points of a corner at knot K1 between K0->K1 and K1->K2 (place_corner): X1 = K1 and
// X0, X2 on the two segments at the same distance h = (1 - lambda) min(|K1-K0|, |K2-K1|) from
// the knot. lambda is, as in the authors' code, the fraction of the (shorter) segment from its
// far end at which X0 lies: lambda = 0.85 puts X0 at 85 % of K0->K1, i.e. 15 % before the knot.
// Shrinking lambda (0.85, 0.80, ... in steps of 0.05, fit_corner) moves X0 and X2 away from the
// knot: the curve grows, R_min grows, and an infeasible corner becomes feasible. Equal legs keep
// the curve symmetric (u_r = 0.5, equal entry and exit speed).

#include "planner/motion_profile.hpp"
#include "planner/trajectory_state.hpp"
#include "planner/types.hpp"

namespace ramp::planner {

struct BezierCurve {
  Vec2 x0{0.0, 0.0};  ///< first control point (on the incoming segment) [m]
  Vec2 x1{0.0, 0.0};  ///< middle control point (the knot) [m]
  Vec2 x2{0.0, 0.0};  ///< last control point (on the outgoing segment) [m]
  double A{0.0}, B{0.0}, C{0.0}, D{0.0};  ///< the paper's constants [m]

  BezierCurve() = default;
  BezierCurve(const Vec2& p0, const Vec2& p1, const Vec2& p2);

  Vec2 position(double u) const;                        ///< Eq. 2 [m]
  Vec2 tangent(double u) const { return {A * u + C, B * u + D}; }  ///< B'(u) [m]
  Vec2 velocity(double u, double ud) const { return tangent(u) * ud; }  ///< Eq. 3 [m/s]
  Vec2 acceleration(double u, double ud, double udd) const;  ///< Eq. 4 [m/s^2]
  double cross() const { return B * C - A * D; }             ///< B' x B'' [m^2], sign = turn direction
  double speed_factor(double u) const { return tangent(u).norm(); }  ///< |B'(u)| [m]
  double max_speed_factor() const;                            ///< max |B'| on [0, 1] [m]
  double u_r() const;                                         ///< Eq. 7 clamped to [0, 1]
  double r_min() const;                                       ///< Eq. 8 [m]; +inf when straight
  double radius(double u) const;                              ///< [m]; +inf when straight
  /// Signed curvature at u, B' x B'' / |B'|^3 (> 0 turning left; 0 where |B'| = 0) [1/m].
  double curvature(double u) const {
    const double s = speed_factor(u);
    return s > 0.0 ? cross() / (s * s * s) : 0.0;
  }
  double heading(double u) const;                             ///< direction of B'(u) [rad]

  /// The robot's state at parameter u with u' [1/s], u'' [1/s^2] (t left 0).
  TrajectoryState state(double u, double ud, double udd) const;
};

/// Eq. 5: u' at the start from the speed v0 [m/s] along the first leg.
inline double u_dot_0(const BezierCurve& c, double v0) { return v0 / c.speed_factor(0.0); }

/// Eq. 6 as a speed bound: the largest u' [1/s] that keeps v <= limits.v everywhere.
inline double u_dot_max(const BezierCurve& c, const Limits& limits) { return limits.v / c.max_speed_factor(); }

/// What check_curve() found.
struct CurveCheck {
  bool feasible{false};
  double u_r{0.0};        ///< parameter of the smallest radius
  double r_min{0.0};      ///< [m]
  double ud_max{0.0};     ///< u'_max [1/s]
  double udd_max{0.0};    ///< u''_max [1/s^2]; <= 0 when the curve's own bending needs more than a_max
  double w_r{0.0};        ///< v(u_r) / R_min at u'_max [rad/s]
};

/// The feasibility test of the header comment. slow_for_turn_rate (not the paper's test): u'_max
/// is also capped at w_max |B'(u_r)|^2 / |BC - AD|, so a curve too tight for w_max at full speed
/// is driven slower instead of rejected; then only R_min and a_max decide.
CurveCheck check_curve(const BezierCurve& c, const Limits& limits, bool slow_for_turn_rate = false);

/// Corner at k1 with equal legs (1 - lambda) min(|k1-k0|, |k2-k1|), lambda in (0, 1).
BezierCurve place_corner(const Vec2& k0, const Vec2& k1, const Vec2& k2, double lambda);

/// Lambda search: lambda = lambda_start, lambda_start - step, ... while >= lambda_min (bounded);
/// the first feasible corner goes to out/check, its lambda to lambda_used. False if none.
bool fit_corner(const Vec2& k0, const Vec2& k1, const Vec2& k2, const Limits& limits, double lambda_start,
                double lambda_step, double lambda_min, BezierCurve& out, CurveCheck& check, double& lambda_used);

/// The u-profile from (0, ud0) to (1, ud1) within (ud_max, udd_max) of check (1-DOF generator).
ProfileStatus u_profile(const CurveCheck& check, double ud0, double ud1, Profile1D& out);

}  // namespace ramp::planner
