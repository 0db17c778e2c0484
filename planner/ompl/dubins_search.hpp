#pragma once
// One plan of the OMPL baseline: RRTConnect on OMPL's Dubins state space (forward arcs of the
// turning radius and straights), from the robot's state to the goal, against the obstacles'
// predictions; the path found simplified (PathSimplifier) and time-parameterised into a
// Trajectory (planner/speed_chain.hpp). The header keeps OMPL out of its includers.
//
// Every random draw is seeded from the run's seed: states and goal headings come from our Rng
// (our own state sampler and goal), the simplifier's OMPL RNG is reseeded from it at each plan,
// and the trees' nearest neighbours are OMPL's exact linear search (no random draw; GNAT would
// draw, and needs a metric). RRTConnect itself draws nothing, so a plan depends on the seed, the
// inputs and the budget alone.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "planner/collision_checker.hpp"
#include "planner/ompl/ompl_params.hpp"
#include "planner/planner.hpp"
#include "planner/trajectory.hpp"

namespace ramp::planner {

enum class SearchStatus {
  found,          ///< a path to the goal, in `out`
  no_path,        ///< none within the budget
  invalid_start,  ///< the robot's state itself collides as predicted
};

struct SearchStats {
  std::int64_t iterations{0};  ///< RRTConnect iterations spent
  int path_states{0};          ///< states of the simplified path
};

class DubinsSearch {
 public:
  /// `query` gives the margins, the goal and where the robot's centre may be ([lo, hi]).
  DubinsSearch(const OmplParams& params, const RobotModel& robot, const Task& task, const CollisionQuery& query,
               double sample_dt, std::uint64_t seed);
  ~DubinsSearch();
  DubinsSearch(const DubinsSearch&) = delete;
  DubinsSearch& operator=(const DubinsSearch&) = delete;

  /// Turning radius of the Dubins space [m].
  double turning_radius() const;

  /// Plan from `start` (its t, pose and forward speed) against `obstacles` as predicted; stop
  /// the search when spend() returns false (called once per iteration). On `found`, `out` is
  /// the trajectory (from start.t, ending at rest at the goal) and `waypoints` the path's states.
  SearchStatus search(const TrajectoryState& start, const std::vector<PredictedObstacle>& obstacles,
                      const std::function<bool()>& spend, Trajectory& out, std::vector<Vec2>& waypoints,
                      SearchStats& stats);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ramp::planner
