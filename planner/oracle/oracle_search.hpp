#pragma once
// The oracle's search: the minimum-time motion from the robot's state to the goal region
// against the exact future of every obstacle (planner/oracle/obstacle_future.hpp).
//
// A kinodynamic A* over (x, y, theta, v, w, t). Its edges are motion primitives: speed and
// turn-rate targets held for primitive_time, simulated step by step with the world's own drive
// model (drive_step.hpp: the speeds move toward the targets within a and alpha, forward only,
// no sideways motion), so waiting, turning in place, braking and arcs are all primitives and
// the world can replay the plan step by step. Every physics step of a primitive is checked:
// the robot's footprint against every obstacle's footprint at that step (exact convex
// polygons or circles, closer than `margin` touches) after a broad phase on the obstacles'
// bounding circles over the primitive's time window, and against the box the footprint must
// stay in (the region grown by the world's free margin, the region itself inside walls). The
// goal is reached at the first step at which the centre is within the goal tolerance; nothing
// after it is checked (the run ends there). The cost is time; the heuristic is the time to
// cover the remaining distance (the straight line, or the way around what never moves,
// static_distance.hpp) at the robot's top speed after accelerating from its current speed.
// Duplicates are detected on bins of (x, y, heading, speed level, turn-rate level, primitive
// index): the first state popped in a bin closes it. The search is bounded by the number of
// nodes expanded (deterministic), and by the future's end in time.

#include <cstdint>
#include <vector>

#include "planner/oracle/drive_step.hpp"
#include "planner/oracle/obstacle_future.hpp"
#include "planner/oracle/oracle_params.hpp"
#include "planner/planner.hpp"

namespace ramp::planner {

enum class OracleStatus {
  found,   ///< a collision-free trajectory to the goal
  none,    ///< no collision-free trajectory exists at this resolution (the search ran out of states)
  budget,  ///< the search gave up after max_expansions nodes
};

const char* to_string(OracleStatus s);

struct OracleResult {
  OracleStatus status{OracleStatus::none};
  std::int64_t expanded{0};   ///< nodes expanded
  std::int64_t generated{0};  ///< nodes put on the open list
  double time_to_goal{0.0};   ///< planned time from the start state to the goal [s]; found only
  /// The plan, one state per physics step from the start (states[k] at start.t + k dt), to the
  /// goal and then tail_time more of its last primitive; targets[k] the command of step k.
  std::vector<DriveState> states;
  std::vector<Twist> targets;
  int goal_step{0};  ///< index into states at which the goal is reached
};

/// Search from `start` (at start.t, a multiple of future.dt) to task's goal region.
OracleResult oracle_search(const ObstacleFuture& future, const RobotModel& robot, const Task& task,
                           const BodyState& start, const OracleParams& params);

}  // namespace ramp::planner
