#pragma once
// Collision checking of a robot trajectory against the obstacles' predicted trajectories over
// the same times (paper Sec. III-C), sample by sample, stopping at the first collision.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "planner/footprint_overlap.hpp"
#include "planner/prediction.hpp"
#include "planner/trajectory.hpp"

namespace ramp::planner {

/// An obstacle as the planner knows it: its footprint and predicted motion.
struct PredictedObstacle {
  Footprint footprint;
  Prediction prediction;
};

class PredictionBins;

struct CollisionQuery {
  const Footprint* robot{nullptr};
  double margin{0.0};         ///< distance that still counts as a collision [m]
  double margin_growth{0.0};  ///< added margin per second past the obstacle's sensing [m/s]
  bool exact{false};          ///< exact polygons instead of circumcircles
  Vec2 goal{0.0, 0.0};        ///< the run ends once the robot's centre is within goal_radius of it [m]
  double goal_radius{-1.0};   ///< [m]; negative: no goal, check the whole span
  /// Where the robot's centre may be: a sample outside [lo, hi] collides with the world's edge
  /// (a trajectory that starts outside may not go further out).
  Vec2 lo{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  Vec2 hi{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  /// lo and hi from a box (a planner's centre_bounds).
  void keep_centre_in(const CentreBox& b) {
    lo = b.lo;
    hi = b.hi;
  }
  /// Gaps above this need not be measured exactly (the caller's clearance cost ignores them): a
  /// broad phase skips obstacles that stay further away. 0: only collisions matter [m].
  double clearance_cap{std::numeric_limits<double>::infinity()};
  /// Optional, filled from the obstacles the query is checked against (ignored when its count
  /// differs): the broad phase then bounds the obstacles from it instead of evaluating their
  /// predictions, and skips samples at which an obstacle stays further than the cap.
  const PredictionBins* bins{nullptr};
};

/// Where each obstacle's predicted centre may be, for the broad phase: its centre at the middle
/// of each bin of `width` seconds from its sensing to its prediction's horizon. Over [a, b] the
/// centre stays within speed * max(|a - tc|, |b - tc|) of the centre at any time tc (it moves at
/// most that fast). Fill once per sensing cycle, check many trajectories with it.
class PredictionBins {
 public:
  void fill(const std::vector<PredictedObstacle>& obstacles, double width = 0.1);
  std::size_t size() const { return obs_.size(); }
  /// A circle that holds obstacle i's predicted centre at every time of [a, b] (a <= b) [m].
  void bound(std::size_t i, double a, double b, Vec2& centre, double& radius) const {
    const Bins& o = obs_[i];
    const double k = std::floor((0.5 * (a + b) - o.t0) * inv_width_);
    const double last = static_cast<double>(o.n - 1);
    const std::size_t j = o.first + (k <= 0.0 ? 0 : k >= last ? o.n - 1 : static_cast<std::size_t>(k));
    centre = centres_[j];
    radius = o.speed * std::max(std::abs(a - times_[j]), std::abs(b - times_[j]));
  }

 private:
  struct Bins {
    double t0{0.0};     ///< sensing time [s]
    double speed{0.0};  ///< [m/s]
    std::size_t first{0}, n{0};
  };
  double width_{0.1}, inv_width_{10.0};
  std::vector<Bins> obs_;
  std::vector<Vec2> centres_;  ///< obstacle i's k-th: at times_[first + k]
  std::vector<double> times_;  ///< t0 + (k + 1/2) width
};

/// The robot at pose `robot` against obstacle o at pose `ob`, closer than `margin` [m] (q.exact:
/// the exact footprints; else their circumcircles)? `gap` gets the distance between the
/// circumcircles less the margin [m].
bool overlaps(const Pose& robot, const PredictedObstacle& o, const Pose& ob, double margin, const CollisionQuery& q,
              double& gap);

/// What check_collisions() found.
struct CollisionResult {
  double time{std::numeric_limits<double>::infinity()};  ///< first collision [s]; +inf if none
  /// Smallest gap between circumcircles before it [m]; exact when it is at most the query's
  /// clearance_cap, otherwise some value above the cap.
  double clearance{std::numeric_limits<double>::infinity()};
};

/// The first collision as first_collision() defines it, and the smallest gap between the
/// robot's and the obstacles' circumcircles (less the margin) over the samples checked.
/// Obstacles predicted to stand are checked up to t_b_standing (>= t_b) and beyond their
/// prediction horizon: what stands still is where the robot will find it.
/// Broad phase: the samples are taken in chunks; an obstacle whose predicted motion over a chunk
/// stays further than the clearance cap from the robot's samples in it is not checked there
/// (with q.bins, nor at a sample it stays that far from); a chunk with no obstacle left, the goal
/// and the world's edge out of reach, is passed over whole. Exact: the same first collision,
/// and the same clearance up to the cap.
CollisionResult check_collisions(const Trajectory& traj, double t_a, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q);

/// The same over samples already taken (e.g. a rollout that is no Trajectory), in time order:
/// every sample up to t_b_standing is checked.
CollisionResult check_collisions(SampleRange samples, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q);

/// The obstacles' predicted poses at a fixed list of times, to check many robot trajectories
/// sampled at those same times (the rollouts of a dynamic window) with one evaluation of each
/// prediction per time.
class PredictedPoses {
 public:
  /// Each obstacle's predicted pose at each of `times` [s].
  void fill(const std::vector<PredictedObstacle>& obstacles, const std::vector<double>& times);
  std::size_t times() const { return n_ == 0 ? 0 : poses_.size() / n_; }
  /// Obstacle i's pose at the k-th time.
  const Pose& at(std::size_t k, std::size_t i) const { return poses_[k * n_ + i]; }

 private:
  std::size_t n_{0};
  std::vector<Pose> poses_;
};

/// The same as the check over samples above, with the obstacles' poses of `poses` (filled from
/// `obstacles`): the k-th sample must be at the table's k-th time (samples past the table's end
/// evaluate the predictions).
CollisionResult check_collisions(SampleRange samples, const PredictedPoses& poses, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q);

/// Time of the first sample of `traj` in [t_a, t_b] at which the robot's centre is outside
/// [q.lo, q.hi] or the robot overlaps an obstacle's prediction, grown by margin + margin_growth (t - t_sensed) (each obstacle only up to its
/// prediction's horizon); +inf when there is none, or when the robot reaches the goal region
/// first (nothing after it matters).
double first_collision(const Trajectory& traj, double t_a, double t_b, const std::vector<PredictedObstacle>& obstacles,
                       const CollisionQuery& q);

}  // namespace ramp::planner
