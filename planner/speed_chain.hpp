#pragma once
// Speeds along a non-holonomic run: a chain of straight pieces, Bezier curves and circular arcs
// driven without stopping, from a given start speed to a given end speed (0 at the knot where the
// holonomic remainder begins, or at the end of a Dubins path). Two passes over at most kMaxPieces
// pieces:
//   backward: the fastest each piece may be entered so that the rest can still slow down in time
//             (a straight of length L: sqrt(v_out^2 + 2 a L); an arc of radius R the same, and at
//             most w_max R; a curve: in u, with its u''_max);
//   forward:  from the start speed, each joint as fast as the pieces and the backward bound allow.
// With joint_dw, an inner joint where the curvature jumps by dk is also at most joint_dw / dk: the
// turn rate then jumps by at most joint_dw there, which the robot, whose turn rate changes at most
// at alpha, tracks with a small heading lag (about joint_dw^2 / (2 alpha)).
// Every joint speed then lies within what its piece can reach, so each 1-DOF profile is of the
// accelerate-coast-decelerate kind with speeds >= min(v_in, v_out): no piece reverses or stops.

#include "planner/bezier.hpp"
#include "planner/trajectory.hpp"

namespace ramp::planner {

class SpeedChain {
 public:
  static constexpr int kMaxPieces = 32;

  void clear() { n_ = 0; }
  /// Keep the first n pieces (n <= size()).
  void truncate(int n) { n_ = n < n_ ? n : n_; }
  int size() const { return n_; }
  /// Straight from a to b (zero length allowed: it only passes the speed on). False when full.
  bool add_straight(const Vec2& a, const Vec2& b);
  /// Curve with its check_curve() result (must be feasible). False when full.
  bool add_curve(const BezierCurve& c, const CurveCheck& k);
  /// Circular arc of `length` [m] from `a` at `heading` [rad] with signed curvature [1/m] (nonzero,
  /// > 0 turning left), driven at most at w_max / |curvature|. False when full.
  bool add_arc(const Vec2& a, double heading, double curvature, double length);

  /// Joint speeds from v_start to v_end [m/s]; false when v_start is too fast for the chain (it
  /// cannot slow down in time) or v_end cannot be reached. joint_dw > 0 [rad/s]: where two pieces
  /// meet with curvatures k1, k2 (a curve's end, a straight's 0), at most joint_dw / |k2 - k1|,
  /// so that the turn rate the robot must change there at once (alpha is finite) stays small.
  bool plan(double v_start, double v_end, const Limits& limits, double joint_dw = 0.0);
  /// Speed at joint i (0 = start, size() = end) after plan() [m/s].
  double speed(int i) const { return speed_[i]; }

  /// Append the pieces with their profiles to out (after a successful plan()).
  void append_to(Trajectory& out, const Limits& limits) const;

 private:
  enum class Kind : unsigned char { straight, curve, arc };
  struct Piece {
    Kind kind{Kind::straight};
    Vec2 a{0.0, 0.0}, dir{1.0, 0.0};  ///< straight: start point, unit direction; arc: start point
    double length{0.0};                ///< straight, arc [m]
    double heading{0.0};               ///< arc: start heading [rad]
    double curvature{0.0};             ///< arc [1/m]
    BezierCurve bezier;
    CurveCheck check;
    double s0{0.0}, s1{0.0};  ///< curve: |B'(0)|, |B'(1)| [m]
  };
  /// Fastest a straight or an arc may be driven, beyond v_max (+inf for a straight) [m/s].
  static double piece_vmax(const Piece& p, const Limits& lim);
  /// Signed curvature where piece p begins (end = false) or ends [1/m].
  static double piece_curvature(const Piece& p, bool end);
  /// Nothing to drive: a zero-length straight or arc (it only passes the speed on).
  static bool empty(const Piece& p) { return p.kind != Kind::curve && !(p.length > 0.0); }

  Piece p_[kMaxPieces];
  double speed_[kMaxPieces + 1]{};
  int n_{0};
};

}  // namespace ramp::planner
