#include "planner/collision_checker.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::planner {

bool overlaps(const Pose& robot, const PredictedObstacle& o, const Pose& ob, double margin, const CollisionQuery& q,
              double& gap) {
  gap = std::hypot(robot.x - ob.x, robot.y - ob.y) - q.robot->radius - o.footprint.radius - margin;
  return q.exact ? footprints_overlap(*q.robot, robot, o.footprint, ob, margin) : gap < 0.0;
}

namespace {

constexpr std::size_t kChunk = 8;  ///< samples per broad-phase chunk

/// Smallest circle around the positions of samples [first, last) (the box's circumcircle).
void bound(const TrajectoryState* first, const TrajectoryState* last, Vec2& centre, double& radius) {
  double x0 = first->x, x1 = first->x, y0 = first->y, y1 = first->y;
  for (const TrajectoryState* s = first + 1; s < last; ++s) {
    x0 = std::min(x0, s->x), x1 = std::max(x1, s->x);
    y0 = std::min(y0, s->y), y1 = std::max(y1, s->y);
  }
  centre = Vec2(0.5 * (x0 + x1), 0.5 * (y0 + y1));
  radius = 0.5 * std::hypot(x1 - x0, y1 - y0);
}

/// The check over samples, with obstacle i's pose at the k-th sample from pose_of(k, i, o, t).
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
  const double cap = std::max(0.0, q.clearance_cap);
  bool first = true;
  double allowed_out = 0.0;
  std::vector<std::size_t> near;  // the obstacles that may come within the cap in a chunk
  near.reserve(obstacles.size());
  for (const TrajectoryState* chunk = samples.begin(); chunk < samples.end(); chunk += kChunk) {
    const TrajectoryState* chunk_end = std::min(chunk + kChunk, samples.end());
    Vec2 rc;
    double rr = 0.0;
    bound(chunk, chunk_end, rc, rr);
    const double t0 = chunk->t, t1 = (chunk_end - 1)->t;
    near.clear();
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const PredictedObstacle& o = obstacles[i];
      const bool standing = o.prediction.motion() == Prediction::Motion::standing;
      const double until = standing ? t_b_standing : std::min(t_b, o.prediction.until());
      if (t0 > until) continue;
      // Where its centre may be over [t0, min(t1, until)]: around the middle, its speed times half the span.
      const double a = std::max(t0, o.prediction.sensed_at()), b = std::min(t1, until);
      const double tm = 0.5 * (a + std::max(a, b));
      const Pose om = o.prediction.at(tm);
      const double or_ = o.prediction.speed() * 0.5 * std::max(0.0, std::max(a, b) - a);
      const double margin = q.margin + q.margin_growth * std::max(0.0, t1 - o.prediction.sensed_at());
      const double lower = std::hypot(rc.x() - om.x, rc.y() - om.y) - rr - or_ - q.robot->radius - o.footprint.radius -
                           margin;
      if (lower <= cap) near.push_back(i);
    }
    for (const TrajectoryState* it = chunk; it < chunk_end; ++it) {
      const TrajectoryState& s = *it;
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
      const std::size_t k = static_cast<std::size_t>(it - samples.begin());
      for (const std::size_t i : near) {
        const PredictedObstacle& o = obstacles[i];
        const bool standing = o.prediction.motion() == Prediction::Motion::standing;
        if (standing ? s.t > t_b_standing : (s.t > t_b || s.t > o.prediction.until())) continue;
        const Pose ob = pose_of(k, i, o, s.t);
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
  }
  return r;
}

}  // namespace

CollisionResult check_collisions(const Trajectory& traj, double t_a, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q) {
  if (!(t_b >= t_a)) return CollisionResult{};
  t_b_standing = std::max(t_b, t_b_standing);
  return check_collisions(traj.samples_between(t_a, t_b_standing), t_b, t_b_standing, obstacles, q);
}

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
