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

constexpr std::size_t kChunk = 8;       ///< samples per broad-phase chunk
constexpr std::size_t kGroup = 4 * kChunk;  ///< samples per group of chunks (the first level)

/// Bounding box of the positions of samples [first, last).
struct Box {
  double x0, x1, y0, y1;
};
Box bound(const TrajectoryState* first, const TrajectoryState* last) {
  Box b{first->x, first->x, first->y, first->y};
  for (const TrajectoryState* s = first + 1; s < last; ++s) {
    b.x0 = std::min(b.x0, s->x), b.x1 = std::max(b.x1, s->x);
    b.y0 = std::min(b.y0, s->y), b.y1 = std::max(b.y1, s->y);
  }
  return b;
}

/// Rounding allowance of the broad phase's distance bounds: it keeps what is this close to
/// its threshold [m].
constexpr double kSlack = 1e-6;

/// Is point p further than `reach` from c (reach may be +inf)?
bool beyond(const Vec2& p, const Vec2& c, double reach) {
  const double r = reach + kSlack;
  return (p - c).squaredNorm() > r * r;
}

/// An obstacle still to be checked: until when, from when its margin grows.
struct Active {
  std::size_t i;
  double until;      ///< last time it is checked at [s]
  double sensed_at;  ///< [s]
  double radius;     ///< its footprint's circumradius [m]
  bool standing;
};

/// The check over samples, with obstacle i's pose at the k-th sample from pose_of(k, i, o, t).
/// The samples begin at `start`; more(n) gives the end of the first n (fewer at the end of the
/// samples to check), so that samples past a collision need not be computed.
template <class More, class PoseOf>
CollisionResult check_samples(const TrajectoryState* start, More more, double t_b, double t_b_standing,
                              const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q,
                              PoseOf pose_of) {
  CollisionResult r;
  t_b_standing = std::max(t_b, t_b_standing);
  const bool bounded = std::isfinite(q.lo.x()) || std::isfinite(q.lo.y()) || std::isfinite(q.hi.x()) ||
                       std::isfinite(q.hi.y());
  if (obstacles.empty() && !bounded) return r;
  const double goal_r2 = q.goal_radius * q.goal_radius;
  const double cap = std::max(0.0, q.clearance_cap);
  const PredictionBins* bins = q.bins && q.bins->size() == obstacles.size() ? q.bins : nullptr;
  const double robot_r = q.robot->radius;
  bool first = true;
  double allowed_out = 0.0;
  // Scratch kept between calls (no allocation once grown): the obstacles not yet past their
  // last checked time, those that may come within the cap in a group of chunks, in a chunk.
  thread_local std::vector<Active> active;
  thread_local std::vector<const Active*> group, near;
  active.clear();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Prediction& p = obstacles[i].prediction;
    const bool standing = p.motion() == Prediction::Motion::standing;
    active.push_back({i, standing ? t_b_standing : std::min(t_b, p.until()), p.sensed_at(),
                      obstacles[i].footprint.radius, standing});
  }
  // Where obstacle o's centre may be over [t0, min(t1, until)], and is it within the cap of
  // a circle (centre rc, radius rr) of the robot's positions then?
  const auto may_come_near = [&](const Active& o, double t0, double t1, const Vec2& rc, double rr) {
    const Prediction& p = obstacles[o.i].prediction;
    const double a = std::max(t0, o.sensed_at), b = std::max(a, std::min(t1, o.until));
    Vec2 om;
    double or_ = 0.0;
    if (bins) {
      bins->bound(o.i, a, b, om, or_);
    } else {  // around the middle, its speed times half the span
      const Pose pm = p.at(0.5 * (a + b));
      om = Vec2(pm.x, pm.y);
      or_ = p.speed() * 0.5 * (b - a);
    }
    const double margin = q.margin + q.margin_growth * std::max(0.0, t1 - o.sensed_at);
    return !beyond(rc, om, rr + or_ + robot_r + o.radius + margin + cap);
  };
  const auto circle = [](const Box& b, Vec2& c, double& r) {  // the box's circumcircle
    c = Vec2(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1));
    r = 0.5 * std::hypot(b.x1 - b.x0, b.y1 - b.y0);
  };
  const TrajectoryState* end = start;
  for (const TrajectoryState* chunk = start;; chunk += kChunk) {
    const std::size_t index = static_cast<std::size_t>(chunk - start);
    if (index % kGroup == 0) end = more(index + kGroup);  // the samples of a new group of chunks
    if (chunk >= end) break;
    const TrajectoryState* chunk_end = std::min(chunk + kChunk, end);
    const Box box = bound(chunk, chunk_end);
    const double t0 = chunk->t, t1 = (chunk_end - 1)->t;
    if (index % kGroup == 0) {
      // A new group of chunks: the obstacles that may come near in it.
      active.erase(std::remove_if(active.begin(), active.end(), [&](const Active& a) { return t0 > a.until; }),
                   active.end());
      group.clear();
      if (!active.empty()) {
        const TrajectoryState* group_end = std::min(chunk + kGroup, end);
        Vec2 gc;
        double gr = 0.0;
        circle(bound(chunk, group_end), gc, gr);
        for (const Active& o : active)
          if (may_come_near(o, t0, (group_end - 1)->t, gc, gr)) group.push_back(&o);
      }
    }
    near.clear();
    if (!group.empty()) {
      Vec2 rc;
      double rr = 0.0;
      circle(box, rc, rr);
      for (const Active* o : group)
        if (o->until >= t0 && may_come_near(*o, t0, t1, rc, rr)) near.push_back(o);
    }
    if (near.empty() && !(bounded && first)) {
      // Nothing to check here: pass over the chunk unless a sample may be in the goal region
      // or further out than allowed (the box bounds both, in the same arithmetic).
      const bool goal = q.goal_radius >= 0.0 &&
                        Vec2(std::max({0.0, box.x0 - q.goal.x(), q.goal.x() - box.x1}),
                             std::max({0.0, box.y0 - q.goal.y(), q.goal.y() - box.y1}))
                                .squaredNorm() <= goal_r2;
      const bool out = bounded && std::max({q.lo.x() - box.x0, q.lo.y() - box.y0, box.x1 - q.hi.x(),
                                            box.y1 - q.hi.y()}) > allowed_out + 1e-9;
      if (!goal && !out) continue;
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
      const std::size_t k = static_cast<std::size_t>(it - start);
      for (const Active* a : near) {
        if (s.t > a->until) continue;
        const PredictedObstacle& o = obstacles[a->i];
        // The margin grows with the look-ahead up to t_b (an obstacle's motion may change, a
        // standing one may start); a standing obstacle checked beyond t_b keeps the base margin.
        const double ahead = a->standing && s.t > t_b ? 0.0 : s.t - a->sensed_at;
        const double margin = q.margin + q.margin_growth * std::max(0.0, ahead);
        if (bins) {  // no need to evaluate the prediction if it stays beyond the cap here
          Vec2 c;
          double rad = 0.0;
          bins->bound(a->i, s.t, s.t, c, rad);
          if (beyond(s.position(), c, rad + robot_r + a->radius + margin + cap)) continue;
        }
        const Pose ob = pose_of(k, a->i, o, s.t);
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

/// check_samples()'s `more` of samples all taken already.
auto all_of(SampleRange samples) {
  return [samples](std::size_t n) { return samples.begin() + std::min(n, samples.size()); };
}

Pose predicted_pose(std::size_t, std::size_t, const PredictedObstacle& o, double t) { return o.prediction.at(t); }

}  // namespace

CollisionResult check_collisions(const Trajectory& traj, double t_a, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q) {
  if (!(t_b >= t_a)) return CollisionResult{};
  t_b_standing = std::max(t_b, t_b_standing);
  // The trajectory's samples in [t_a, t_b_standing], computed as the check gets to them.
  const std::size_t lo = traj.first_sample_at(t_a);
  const SampleRange head = traj.samples_up_to(lo, 0, t_b_standing);
  return check_samples(
      head.begin(), [&](std::size_t n) { return traj.samples_up_to(lo, n, t_b_standing).end(); }, t_b, t_b_standing,
      obstacles, q, predicted_pose);
}

CollisionResult check_collisions(SampleRange samples, double t_b, double t_b_standing,
                                 const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q) {
  return check_samples(samples.begin(), all_of(samples), t_b, t_b_standing, obstacles, q, predicted_pose);
}

void PredictionBins::fill(const std::vector<PredictedObstacle>& obstacles, double width) {
  width_ = width > 0.0 ? width : 0.1;
  inv_width_ = 1.0 / width_;
  obs_.clear();
  centres_.clear();
  times_.clear();
  for (const PredictedObstacle& o : obstacles) {
    const Prediction& p = o.prediction;
    Bins b;
    b.t0 = p.sensed_at();
    b.speed = p.speed();
    b.first = centres_.size();
    // One bin for what stands (it stays where it is); else bins up to the horizon.
    b.n = b.speed > 0.0 ? static_cast<std::size_t>(std::max(1.0, std::ceil((p.until() - b.t0) / width_))) : 1;
    for (std::size_t k = 0; k < b.n; ++k) {
      const double t = b.t0 + (static_cast<double>(k) + 0.5) * width_;
      times_.push_back(t);
      centres_.push_back(p.centre_at(t));
    }
    obs_.push_back(b);
  }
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
  return check_samples(samples.begin(), all_of(samples), t_b, t_b_standing, obstacles, q,
                       [&](std::size_t k, std::size_t i, const PredictedObstacle& o, double t) {
                         return k < known ? poses.at(k, i) : o.prediction.at(t);
                       });
}

double first_collision(const Trajectory& traj, double t_a, double t_b, const std::vector<PredictedObstacle>& obstacles,
                       const CollisionQuery& q) {
  return check_collisions(traj, t_a, t_b, t_b, obstacles, q).time;
}

}  // namespace ramp::planner
