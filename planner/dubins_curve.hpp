#pragma once
// The shortest Dubins curve between two poses: forward motion on circular arcs of radius R and
// straights, at most three pieces, one of the six words LSL, RSR, RSL, LSR, RLR, LRL (Dubins
// 1957; the closed forms of Shkel and Lumelsky 2001). In the frame where the goal lies at
// distance d R along +x, with start and goal headings alpha and beta, each word gives the pieces'
// lengths t, p, q in units of R, or none; the shortest is taken.
//
// The OMPL baseline computes its Dubins distances and interpolations with this: OMPL 1.5.2 as
// Debian builds it (assertions on) aborts inside its own Dubins code when the angle of a first
// arc is rounded to 0 from just below 2 pi before a long straight (the assertion's 2e-6 is below
// the error of its own rounding), which happened in about one run in ten.

#include "planner/types.hpp"

namespace ramp::planner {

struct DubinsCurve {
  /// The six words in OMPL's order (DubinsStateSpace::dubinsPathType).
  enum Word : int { lsl = 0, rsr, rsl, lsr, rlr, lrl };
  Word word{lsl};
  int turn[3]{1, 0, 1};         ///< per piece: +1 left, -1 right, 0 straight
  double length[3]{0, 0, 0};    ///< per piece [m]
  double total() const { return length[0] + length[1] + length[2]; }  ///< [m]
};

/// The shortest Dubins curve from a to b with turning radius `radius` > 0 [m].
DubinsCurve shortest_dubins(const Pose& a, const Pose& b, double radius);

/// The pose reached from `a` after `s` metres along `curve` (clamped to its length).
Pose dubins_pose(const Pose& a, const DubinsCurve& curve, double radius, double s);

}  // namespace ramp::planner
