#include "planner/collision_checker.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::planner {

CollisionResult check_collisions(const Trajectory& traj, double t_a, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q) {
  if (!(t_b >= t_a)) return CollisionResult{};
  t_b_standing = std::max(t_b, t_b_standing);
  return check_collisions(traj.samples_between(t_a, t_b_standing), t_b, t_b_standing, obstacles, q);
}

namespace {

/// The check over samples, with the k-th sample's pose of obstacle i from pose_of(k, i, o, t).
template <class PoseOf>
CollisionResult check_samples(SampleRange samples, double t_b, double t_b_standing,
                              const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q,
                              PoseOf pose_of) {
  CollisionResult r;
  t_b_standing = std::max(t_b, t_b_standing);
  const bool bounded = std::isfinite(q.lo.x()) || std::isfinite(q.lo.y()) || std::isfinite(q.hi.x()) ||
                       std::isfinite(q.hi.y());
  if (obstacles.empty() && !bounded) return r;
  const double goal_r2 = q.goal_radius * q.goal_radius;
  bool first = true;
  double allowed_out = 0.0;
  std::size_t k = 0;
  for (const TrajectoryState& s : samples) {
    if (q.goal_radius >= 0.0 && (s.position() - q.goal).squaredNorm() <= goal_r2) return r;
    if (bounded) {
      // How far the centre is outside [lo, hi]; a robot that is already out (close to a wall
      // at the start) may move along or back in, not further out.
      const double out = std::max({q.lo.x() - s.x, q.lo.y() - s.y, s.x - q.hi.x(), s.y - q.hi.y()});
      if (first) allowed_out = std::max(0.0, out);
      if (out > allowed_out + 1e-9) {
        r.time = s.t;
        return r;
      }
      first = false;
    }
    const Pose robot{s.x, s.y, s.theta};
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const PredictedObstacle& o = obstacles[i];
      const bool standing = o.prediction.motion() == Prediction::Motion::standing;
      if (standing ? s.t > t_b_standing : (s.t > t_b || s.t > o.prediction.until())) continue;
      const Pose ob = pose_of(k, i, o, s.t);
      // The margin grows with the look-ahead up to t_b (an obstacle's motion may change, a
      // standing one may start); a standing obstacle checked beyond t_b keeps the base margin.
      const double ahead = standing && s.t > t_b ? 0.0 : s.t - o.prediction.sensed_at();
      const double margin = q.margin + q.margin_growth * std::max(0.0, ahead);
      const double gap = std::hypot(robot.x - ob.x, robot.y - ob.y) - q.robot->radius - o.footprint.radius - margin;
      const bool hit = q.exact ? footprints_overlap(*q.robot, robot, o.footprint, ob, margin) : gap < 0.0;
      if (hit) {
        r.time = s.t;
        return r;
      }
      r.clearance = std::min(r.clearance, gap);
    }
    ++k;
  }
  return r;
}

}  // namespace

CollisionResult check_collisions(SampleRange samples, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q) {
  return check_samples(samples, t_b, t_b_standing, obstacles, q,
                       [](std::size_t, std::size_t, const PredictedObstacle& o, double t) { return o.prediction.at(t); });
}

void PredictedPoses::fill(const std::vector<PredictedObstacle>& obstacles, const std::vector<double>& times) {
  n_ = obstacles.size();
  poses_.clear();
  for (const double t : times)
    for (const PredictedObstacle& o : obstacles) poses_.push_back(o.prediction.at(t));
}

CollisionResult check_collisions(SampleRange samples, const PredictedPoses& poses, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q) {
  const std::size_t known = poses.times();
  return check_samples(samples, t_b, t_b_standing, obstacles, q,
                       [&](std::size_t k, std::size_t i, const PredictedObstacle& o, double t) {
                         return k < known ? poses.at(k, i) : o.prediction.at(t);
                       });
}

double first_collision(const Trajectory& traj, double t_a, double t_b, const std::vector<PredictedObstacle>& obstacles,
                       const CollisionQuery& q) {
  return check_collisions(traj, t_a, t_b, t_b, obstacles, q).time;
}

}  // namespace ramp::planner
