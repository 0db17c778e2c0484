#pragma once
// What RAMP-H's robot does when it is about to be hit where it stands (an obstacle coming at
// it): instead of waiting, it backs off along its heading, or (planner.escape_arcs) takes
// whichever of a few short escapes is hit last: backing off, driving on, and in hybrid mode
// turning away along arcs, forwards or backwards.

#include <vector>

#include "planner/collision_checker.hpp"
#include "planner/genetic_operators.hpp"
#include "planner/types.hpp"

namespace ramp::planner {

struct EscapeParams {
  Limits limits;
  double distance{0.4};  ///< how far an escape drives [m]
  bool arcs{false};      ///< besides backing off: driving on, and (hybrid) arcs
  bool hybrid{true};     ///< arcs are non-holonomic motion: hybrid mode only
  KnotBox box{Vec2(0.0, 0.0)};  ///< where the robot's centre may go when backing off straight
  double dt{0.05};       ///< sample step of the escapes [s]
};

/// Backing off from state s (at time s.t) along the heading by up to p.distance, the centre
/// staying in p.box, into `out`. False if there is not 5 cm of room or no profile.
bool back_off(const TrajectoryState& s, const EscapeParams& p, Trajectory& out);

/// The escape from state s hit last within [s.t, s.t + horizon] into `out`: backing off
/// straight (back_off), then with p.arcs driving on, and in hybrid mode arcs of curvature +-k/2
/// and +-k either way (k: the tightest turn at full speed), p.distance far; with p.arcs none
/// that leaves the free space of `q` (escapes creeping outwards one after another would take the
/// robot into the world's edge). Of escapes not hit within the horizon, the one whose smallest
/// predicted gap to the obstacles (up to q.clearance_cap) is largest; backing off on a tie. Its
/// first collision [s] (+inf: none), -inf if none was built.
double best_escape(const TrajectoryState& s, double horizon, const EscapeParams& p,
                   const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q, Trajectory& out);

}  // namespace ramp::planner
