#pragma once
// Motion at a constant (v, w): the circular arcs the dynamic window approach evaluates, and the
// pose reached when braking from (v, w) at full deceleration (where the paper measures the
// heading).

#include <vector>

#include "planner/trajectory_state.hpp"

namespace ramp::planner {

/// Pose after time t [s] at constant (v, w) from `p` (exact; a straight line when w = 0).
Pose arc_pose(const Pose& p, const Twist& c, double t);

/// Pose reached from `p` when v and w both brake to zero at the limits' accelerations.
Pose braking_pose(const Pose& p, const Twist& c, const Limits& limits);

/// The times of a rollout of `steps` steps of dt [s] from t0 [s]: t0 + k dt, k = 0..steps,
/// into `out` (cleared).
void rollout_times(double t0, double dt, int steps, std::vector<double>& out);

/// Samples of the arc from `start` at the times of rollout_times(t0, dt, steps), into `out`
/// (cleared; keeps its storage).
void rollout_arc(const Pose& start, double t0, const Twist& c, double dt, int steps, std::vector<TrajectoryState>& out);

}  // namespace ramp::planner
