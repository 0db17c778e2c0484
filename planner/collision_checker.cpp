#include "planner/collision_checker.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::planner {

bool overlaps(const Pose& robot, const PredictedObstacle& o, const Pose& ob, double margin, const CollisionQuery& q,
              double& gap) {
  gap = std::hypot(robot.x - ob.x, robot.y - ob.y) - q.robot->radius - o.footprint.radius - margin;
  return q.exact ? footprints_overlap(*q.robot, robot, o.footprint, ob, margin) : gap < 0.0;
}

CollisionResult check_collisions(const Trajectory& traj, double t_a, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q) {
  CollisionResult r;
  t_b_standing = std::max(t_b, t_b_standing);
  const bool bounded = std::isfinite(q.lo.x()) || std::isfinite(q.lo.y()) || std::isfinite(q.hi.x()) ||
                       std::isfinite(q.hi.y());
  if ((obstacles.empty() && !bounded) || !(t_b >= t_a)) return r;
  const double goal_r2 = q.goal_radius * q.goal_radius;
  bool first = true;
  double allowed_out = 0.0;
  for (const TrajectoryState& s : traj.samples_between(t_a, t_b_standing)) {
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
    for (const PredictedObstacle& o : obstacles) {
      const bool standing = o.prediction.motion() == Prediction::Motion::standing;
      if (standing ? s.t > t_b_standing : (s.t > t_b || s.t > o.prediction.until())) continue;
      const Pose ob = o.prediction.at(s.t);
      // The margin grows with the look-ahead up to t_b (an obstacle's motion may change, a
      // standing one may start); a standing obstacle checked beyond t_b keeps the base margin.
      const double ahead = standing && s.t > t_b ? 0.0 : s.t - o.prediction.sensed_at();
      const double margin = q.margin + q.margin_growth * std::max(0.0, ahead);
      double gap = 0.0;
      if (overlaps(robot, o, ob, margin, q, gap)) {
        r.time = s.t;
        return r;
      }
      r.clearance = std::min(r.clearance, gap);
    }
  }
  return r;
}

double first_collision(const Trajectory& traj, double t_a, double t_b, const std::vector<PredictedObstacle>& obstacles,
                       const CollisionQuery& q) {
  return check_collisions(traj, t_a, t_b, t_b, obstacles, q).time;
}

}  // namespace ramp::planner
