#pragma once
// The NF1 navigation function of the global dynamic window approach (Brock and Khatib 1999):
// cost to the goal over a grid of free cells, by a wavefront (Dijkstra, 8-connected) from the
// goal, around the obstacles that stand still. DWA heads to the farthest point of its descent
// path that is in sight, instead of to the goal: the remedy for DWA's local minima (an
// obstacle standing on the straight line to the goal). Moving obstacles are the window's.

#include <cstdint>
#include <vector>

#include "planner/types.hpp"

namespace ramp::planner {

/// An obstacle that stands: its footprint where it stands.
struct StandingObstacle {
  Footprint footprint;
  Pose pose;
};

class NavigationFunction {
 public:
  /// Cells of side `res` [m] over [lo, hi] (where the robot's centre may be); a cell is blocked
  /// when a disc of `robot_radius` [m] at its centre comes closer than `margin` [m] to an
  /// obstacle (circumcircles, or the exact polygons when `exact`). Then the cost to `goal`.
  void build(const Vec2& lo, const Vec2& hi, double res, const Vec2& goal, const std::vector<StandingObstacle>& obstacles,
             double robot_radius, double margin, bool exact);
  /// The goal is in a free cell (else target() has nothing to offer).
  bool valid() const { return valid_; }

  /// Where to head from `from` [m]: the farthest point of the steepest descent from the nearest
  /// free cell that a straight line of free cells reaches (the goal itself when it does); false
  /// when no free cell near `from` leads to the goal.
  bool target(const Vec2& from, Vec2& out) const;

  /// Cost to the goal of the cell holding p [m]; +inf when blocked, unreachable or outside.
  double cost(const Vec2& p) const;

 private:
  int cell(const Vec2& p) const;  ///< index, -1 outside
  Vec2 centre(int k) const;
  bool free_at(const Vec2& p) const;
  bool line_free(const Vec2& a, const Vec2& b) const;
  void wavefront(int goal_cell);

  Vec2 lo_{0.0, 0.0};
  double res_{0.05};
  int nx_{0}, ny_{0};
  Vec2 goal_{0.0, 0.0};
  bool valid_{false};
  std::vector<std::uint8_t> blocked_;
  std::vector<double> cost_;
};

}  // namespace ramp::planner
