#pragma once
// Distances to the goal around what never moves: a grid over the box the robot's centre may
// use, with the cells blocked where the robot cannot be whatever its heading (its inscribed
// disc overlaps an obstacle that stands still for the whole run, or leaves the free box), and
// the shortest 8-connected distance from every cell to the goal region (Dijkstra). It gives the
// oracle a lower bound on the path length still to go (an admissible heuristic) and says where
// the goal cannot be reached at all.

#include <vector>

#include "planner/types.hpp"

namespace ramp::planner {

/// An obstacle that stands still for the whole run.
struct FixedObstacle {
  Footprint footprint;
  Pose pose;
};

class StaticDistance {
 public:
  /// `lo`, `hi`: the box the robot's footprint must stay in [m]; `inscribed`: the robot's
  /// inscribed radius [m]; footprints closer than `margin` touch [m]; `cell` [m].
  StaticDistance(const std::vector<FixedObstacle>& fixed, const Vec2& lo, const Vec2& hi, double inscribed,
                 double margin, const Vec2& goal, double goal_tolerance, double cell);

  /// A lower bound of the length of any collision-free path of the robot's centre from p to
  /// the goal region [m]; +inf when there is none; 0 outside the grid.
  double lower_bound(const Vec2& p) const;

  int columns() const { return nx_; }
  int rows() const { return ny_; }

 private:
  Vec2 origin_;
  double cell_{0.05};
  int nx_{0}, ny_{0};
  std::vector<double> dist_;  ///< per cell, row-major [m]; +inf: blocked or cut off from the goal
};

/// Distance from p to a footprint placed at `pose` (0 inside) [m].
double distance_to_footprint(const Vec2& p, const Footprint& f, const Pose& pose);

/// Radius of the largest disc about the body centre inside the footprint [m].
double inscribed_radius(const Footprint& f);

}  // namespace ramp::planner
