#include "planner/ompl/dubins_search.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "planner/dubins_curve.hpp"
#include "planner/rng.hpp"
#include "planner/speed_chain.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ramp::planner {

namespace {

// OMPL logs every plan to stderr through one process-wide handler: silence it once, at static
// initialisation, before any thread of a batch could be planning.
[[maybe_unused]] const bool kOmplQuiet = [] {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  return true;
}();

using SE2 = ob::SE2StateSpace::StateType;

/// Most state checks a plan makes per iteration of its budget (a motion of `range` at
/// `check_step` is some 30).
constexpr std::int64_t kChecksPerIteration = 400;

void set_state(ob::State* s, double x, double y, double yaw) {
  auto* st = s->as<SE2>();
  st->setXY(x, y);
  st->setYaw(yaw);
}

Pose pose_of(const ob::State* s) {
  const auto* st = s->as<SE2>();
  return {st->getX(), st->getY(), st->getYaw()};
}

/// OMPL's Dubins space with two changes:
/// - its curves come from planner/dubins_curve.hpp: OMPL 1.5.2's own Dubins code, built with
///   its assertions on as in Debian, aborts the process on ordinary inputs (a first arc rounded
///   from just below 2 pi to 0 before a long straight fails an assertion tighter than that
///   rounding);
/// - a motion is checked every `step` metres along its curve (the SE(2) default counts
///   segments in position and heading apart and misses the length of a loop: a full turn
///   between two close states of the same heading would be checked once).
class DubinsSpace final : public ob::DubinsStateSpace {
 public:
  DubinsSpace(double radius, double step) : ob::DubinsStateSpace(radius), step_(step) {}
  using ob::DubinsStateSpace::interpolate;

  DubinsCurve curve(const ob::State* a, const ob::State* b) const { return shortest_dubins(pose_of(a), pose_of(b), rho_); }
  double distance(const ob::State* a, const ob::State* b) const override { return curve(a, b).total(); }
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    bool first = true;
    DubinsPath path;
    interpolate(from, to, t, first, path, state);
  }
  void interpolate(const ob::State* from, const ob::State* to, double t, bool& first, DubinsPath& path,
                   ob::State* state) const override {
    if (first) {
      if (t >= 1.0 || t <= 0.0) {
        copyState(state, t >= 1.0 ? to : from);
        return;
      }
      const DubinsCurve c = curve(from, to);
      path = DubinsPath(dubinsPathType[c.word], c.length[0] / rho_, c.length[1] / rho_, c.length[2] / rho_);
      first = false;
    }
    interpolate(from, path, t, state);  // OMPL's walk along the pieces
  }
  unsigned int validSegmentCount(const ob::State* a, const ob::State* b) const override {
    return std::max(1u, static_cast<unsigned int>(std::ceil(distance(a, b) / step_)));
  }

 private:
  double step_;
};

/// Uniform states in the planning box, any heading, from our Rng (OMPL's samplers draw from an
/// RNG seeded by a process-wide generator, which runs sharing a process would share).
class BoxSampler final : public ob::StateSampler {
 public:
  BoxSampler(const ob::StateSpace* space, Rng& rng, const Vec2& lo, const Vec2& hi)
      : ob::StateSampler(space), draw_(rng), lo_(lo), hi_(hi) {}
  void sampleUniform(ob::State* s) override {
    set_state(s, draw_.uniform(lo_.x(), hi_.x()), draw_.uniform(lo_.y(), hi_.y()), draw_.uniform(-kPi, kPi));
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double d) override {
    const auto* n = near->as<SE2>();
    set_state(s, std::clamp(n->getX() + draw_.uniform(-d, d), lo_.x(), hi_.x()),
              std::clamp(n->getY() + draw_.uniform(-d, d), lo_.y(), hi_.y()), wrap_angle(n->getYaw() + draw_.uniform(-d, d)));
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double sd) override {
    const auto* m = mean->as<SE2>();
    set_state(s, std::clamp(m->getX() + sd * draw_.normal(), lo_.x(), hi_.x()),
              std::clamp(m->getY() + sd * draw_.normal(), lo_.y(), hi_.y()), wrap_angle(m->getYaw() + sd * draw_.normal()));
  }

 private:
  Rng& draw_;
  Vec2 lo_, hi_;
};

/// The goal: the robot's centre within the tolerance of the goal point, any heading; sampled at
/// the point with headings within `spread` of `heading`, from our Rng.
class GoalPoint final : public ob::GoalSampleableRegion {
 public:
  GoalPoint(const ob::SpaceInformationPtr& si, const Vec2& goal, double tolerance, double heading, double spread,
            Rng& rng)
      : ob::GoalSampleableRegion(si), goal_(goal), heading_(heading), spread_(spread), draw_(rng) {
    setThreshold(tolerance);
  }
  double distanceGoal(const ob::State* s) const override {
    const auto* st = s->as<SE2>();
    return std::hypot(st->getX() - goal_.x(), st->getY() - goal_.y());
  }
  void sampleGoal(ob::State* s) const override {
    set_state(s, goal_.x(), goal_.y(), wrap_angle(heading_ + spread_ * (2.0 * draw_.uniform() - 1.0)));
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  Vec2 goal_;
  double heading_, spread_;
  Rng& draw_;
};

/// OMPL's exact linear nearest neighbour (the first element of the smallest distance), with
/// the same answers for less work:
/// - pruned: a Dubins curve is never shorter than the straight line between its ends, so an
///   element no nearer in a straight line than the nearest so far is skipped without its curve;
/// - incremental: RRTConnect's connect loop asks again for the same state after each node it
///   adds, and its trees only grow during a plan; the answer for the same state is then the
///   previous one or one of the elements added since, so only those are looked at.
template <typename M>
class NearestDubins final : public ompl::NearestNeighborsLinear<M> {
 public:
  void clear() override {
    ompl::NearestNeighborsLinear<M>::clear();
    scanned_ = 0;
  }
  bool remove(const M& data) override {
    scanned_ = 0;
    return ompl::NearestNeighborsLinear<M>::remove(data);
  }
  M nearest(const M& data) const override {
    const auto& all = this->data_;
    const Pose q = pose_of(data->state);
    if (scanned_ == 0 || scanned_ > all.size() || q.x != last_.x || q.y != last_.y || q.theta != last_.theta) {
      scanned_ = 0;
      pos_ = 0;
      dmin_ = 0.0;
      last_ = q;
    }
    for (std::size_t i = scanned_; i < all.size(); ++i) {
      if (i > 0) {
        const Pose e = pose_of(all[i]->state);
        if (std::hypot(e.x - q.x, e.y - q.y) >= dmin_) continue;
      }
      const double d = this->distFun_(all[i], data);
      if (i == 0 || dmin_ > d) pos_ = i, dmin_ = d;
    }
    scanned_ = all.size();
    if (all.empty()) throw ompl::Exception("No elements found in nearest neighbors data structure");
    return all[pos_];
  }

 private:
  mutable std::size_t scanned_{0};  ///< elements looked at for `last_`
  mutable std::size_t pos_{0};      ///< the nearest of them
  mutable double dmin_{0.0};        ///< its distance [m]
  mutable Pose last_;               ///< the state asked for
};

/// OMPL's simplifier with its RNG seeded by us.
class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace

struct DubinsSearch::Impl {
  Impl(const OmplParams& p, const RobotModel& r, const Task& t, const CollisionQuery& q, double dt,
       std::uint64_t seed)
      : params(p), robot(r), task(t), query(q), sample_dt(dt), rng(Rng::stream(seed, 11)) {
    query.robot = &robot.footprint;
    radius = p.turning_radius_factor * r.limits.v / r.limits.w;
    v_plan = std::min(r.limits.v, r.limits.w * radius);
    // Samples inside the region where the centre may be; the space a little wider, so that a
    // robot that starts outside [lo, hi] (against a wall) is still in it.
    box_lo = query.lo.cwiseMax(Vec2(0.0, 0.0));
    box_hi = query.hi.cwiseMin(t.region);
    const Vec2 mid = 0.5 * (box_lo + box_hi);
    box_lo = box_lo.cwiseMin(mid);
    box_hi = box_hi.cwiseMax(mid);
    const double pad = std::max(t.region.x(), t.region.y());
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, -pad);
    bounds.setLow(1, -pad);
    bounds.setHigh(0, t.region.x() + pad);
    bounds.setHigh(1, t.region.y() + pad);
    space = std::make_shared<DubinsSpace>(radius, p.check_step);
    space->setBounds(bounds);
    space->setStateSamplerAllocator([this](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      return std::make_shared<BoxSampler>(s, rng, box_lo, box_hi);
    });
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<Validity>(si.get(), *this));
    si->setMotionValidator(std::make_shared<ob::DubinsMotionValidator>(si.get()));
    si->setup();
    start_state = si->allocState();
    scratch = si->allocState();
  }
  ~Impl() {
    si->freeState(start_state);
    si->freeState(scratch);
  }

  struct Validity final : ob::StateValidityChecker {
    Validity(ob::SpaceInformation* s, const Impl& i) : ob::StateValidityChecker(s), impl(i) {}
    bool isValid(const ob::State* s) const override { return impl.valid(s); }
    const Impl& impl;
  };

  /// Time to drive d metres from the start's speed, accelerating to v_plan [s].
  double time_to(double d) const {
    const double a = robot.limits.a;
    const double d_acc = (v_plan * v_plan - v0 * v0) / (2.0 * a);
    if (d >= d_acc) return (v_plan - v0) / a + (d - d_acc) / v_plan;
    return (std::sqrt(v0 * v0 + 2.0 * a * d) - v0) / a;
  }

  /// Whether state s is free: its centre within [lo, hi] (grown by how far out the start is) and
  /// clear of every obstacle as predicted at the time the robot reaches it (see time_aware).
  bool valid(const ob::State* s) const {
    // RRTConnect's extend and connect loops check no termination condition: past the cap, every
    // state is invalid, so they end, and the search with them.
    if (--checks_left < 0) return false;
    const Pose p = pose_of(s);
    const Vec2 c(p.x, p.y);
    if (query.goal_radius >= 0.0 && (c - query.goal).squaredNorm() <= query.goal_radius * query.goal_radius)
      return true;  // the run ends there: nothing after it matters
    const double out = std::max({query.lo.x() - p.x, query.lo.y() - p.y, p.x - query.hi.x(), p.y - query.hi.y()});
    if (out > allowed_out + 1e-9) return false;
    if (obstacles->empty()) return true;
    // At the time the robot reaches s driving along the shortest Dubins curve from its state:
    // a lower bound of its time along the path, the exact check of the trajectory follows.
    const double t = t0 + time_to(space->distance(start_state, s));
    for (const PredictedObstacle& o : *obstacles) {
      const bool standing = o.prediction.motion() == Prediction::Motion::standing;
      double ahead;
      Pose ob;
      if (params.time_aware) {
        // As check_collisions(): moving obstacles within t_b and their prediction's horizon,
        // standing ones always, with the base margin beyond t_b.
        if (!standing && (t > t_b || t > o.prediction.until())) continue;
        ob = o.prediction.at(t);
        ahead = standing && t > t_b ? 0.0 : t - o.prediction.sensed_at();
      } else {
        ob = o.prediction.at(t0);  // frozen where it is now, its margin growing with the look-ahead
        ahead = std::min(t, t_b) - o.prediction.sensed_at();
      }
      const double margin = query.margin + query.margin_growth * std::max(0.0, ahead);
      double gap = 0.0;
      if (overlaps(p, o, ob, margin, query, gap)) return false;
    }
    return true;
  }

  /// The goal is a point, its sampled heading arbitrary: give the path's last state the heading
  /// of the shorter valid turn-then-straight arrival from the state before it, if shorter.
  void free_arrival(og::PathGeometric& path) {
    auto& states = path.getStates();
    if (states.size() < 2) return;
    const ob::State* a = states[states.size() - 2];
    const auto* from = a->as<SE2>();
    const double th = from->getYaw();
    double best = space->distance(a, states.back());
    for (const double side : {1.0, -1.0}) {  // left, right
      const Vec2 centre = Vec2(from->getX(), from->getY()) + side * radius * Vec2(-std::sin(th), std::cos(th));
      const Vec2 d = task.goal - centre;
      if (d.norm() <= radius) continue;  // the goal is inside that turning circle
      const double heading = std::atan2(d.y(), d.x()) + side * std::asin(radius / d.norm());
      set_state(scratch, task.goal.x(), task.goal.y(), wrap_angle(heading));
      const double length = space->distance(a, scratch);
      if (length < best - 1e-9 && si->checkMotion(a, scratch)) {
        best = length;
        si->copyState(states.back(), scratch);
      }
    }
  }

  /// The simplified path as Dubins pieces (consecutive arcs of one direction merged) in `chain`.
  bool to_chain(const og::PathGeometric& path) {
    chain.clear();
    const std::size_t n = path.getStateCount();
    const auto* s0 = path.getState(0)->as<SE2>();
    Vec2 pos(s0->getX(), s0->getY());
    double heading = s0->getYaw();
    // The piece being gathered: start, heading, curvature (0: straight), length.
    Vec2 piece_pos = pos;
    double piece_heading = heading, piece_k = 0.0, piece_len = 0.0;
    bool ok = true;
    const auto flush = [&] {
      if (piece_len <= 0.0) return;
      if (piece_k == 0.0)
        ok = ok && chain.add_straight(piece_pos, piece_pos + piece_len * Vec2(std::cos(piece_heading), std::sin(piece_heading)));
      else
        ok = ok && chain.add_arc(piece_pos, piece_heading, piece_k, piece_len);
    };
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const DubinsCurve dc =
          space->curve(path.getState(static_cast<unsigned int>(i)), path.getState(static_cast<unsigned int>(i + 1)));
      for (int k = 0; k < 3; ++k) {
        const double len = dc.length[k];
        if (!(len > 1e-6)) continue;  // ties between words leave arcs of ~1e-9 m
        const double kappa = dc.turn[k] / radius;
        if (kappa != piece_k || piece_len <= 0.0) {
          flush();
          piece_pos = pos;
          piece_heading = heading;
          piece_k = kappa;
          piece_len = 0.0;
        }
        piece_len += len;
        if (kappa == 0.0) {
          pos += len * Vec2(std::cos(heading), std::sin(heading));
        } else {
          const double h1 = heading + kappa * len;
          pos += Vec2(std::sin(h1) - std::sin(heading), std::cos(heading) - std::cos(h1)) / kappa;
          heading = wrap_angle(h1);
        }
      }
    }
    flush();
    return ok && chain.size() > 0;
  }

  SearchStatus search(const TrajectoryState& start, const std::vector<PredictedObstacle>& obs,
                      const std::function<bool()>& spend, Trajectory& out, std::vector<Vec2>& waypoints,
                      SearchStats& stats) {
    t0 = start.t;
    t_b = t0 + params.check_horizon;
    v0 = std::clamp(start.v, 0.0, v_plan);
    obstacles = &obs;
    checks_left = kChecksPerIteration * static_cast<std::int64_t>(params.iterations);
    allowed_out = std::max({0.0, query.lo.x() - start.x, query.lo.y() - start.y, start.x - query.hi.x(),
                            start.y - query.hi.y()});
    set_state(start_state, start.x, start.y, start.theta);
    const Vec2 to_goal = task.goal - start.position();
    const double bearing = task.has_goal_theta ? task.goal_theta : std::atan2(to_goal.y(), to_goal.x());
    stats = SearchStats{};
    try {
      auto pdef = std::make_shared<ob::ProblemDefinition>(si);
      pdef->addStartState(start_state);
      pdef->setGoal(std::make_shared<GoalPoint>(si, task.goal, task.goal_tolerance, bearing,
                                                params.goal_heading_spread, rng));
      og::RRTConnect rrt(si);
      rrt.setRange(params.range);
      // Exact nearest neighbours: OMPL's default on a non-metric space, the approximate
      // NearestNeighborsSqrtApprox, can keep RRTConnect's connect loop, which checks no
      // termination condition, extending from other nodes for ever (seen on a free square).
      rrt.setNearestNeighbors<NearestDubins>();
      rrt.setProblemDefinition(pdef);
      rrt.setup();
      const ob::PlannerTerminationCondition ptc([&] {
        if (!spend()) return true;
        ++stats.iterations;
        return false;
      });
      const ob::PlannerStatus st = rrt.solve(ptc);
      if (st == ob::PlannerStatus::INVALID_START) return SearchStatus::invalid_start;
      if (st != ob::PlannerStatus::EXACT_SOLUTION) return SearchStatus::no_path;
      og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
      SeededSimplifier simplifier(si, static_cast<std::uint32_t>(rng.next() >> 32));
      if (params.simplify_steps > 0) {
        const auto n = static_cast<unsigned int>(params.simplify_steps);
        simplifier.reduceVertices(path, n, n);
        simplifier.shortcutPath(path, n, n);
        simplifier.reduceVertices(path, n, n);
      }
      free_arrival(path);
      stats.path_states = static_cast<int>(path.getStateCount());
      if (!to_chain(path) || !chain.plan(v0, 0.0, robot.limits)) return SearchStatus::no_path;
      waypoints.clear();
      for (const ob::State* s : path.getStates()) waypoints.emplace_back(s->as<SE2>()->getX(), s->as<SE2>()->getY());
    } catch (const std::exception&) {  // OMPL reports misuse by exceptions: no plan this cycle
      return SearchStatus::no_path;
    }
    TrajectoryState s = start;
    s.v = v0;
    s.w = s.a = s.alpha = 0.0;
    out.reset(s);
    chain.append_to(out, robot.limits);
    out.set_knots(waypoints);
    out.finish(sample_dt);
    return SearchStatus::found;
  }

  OmplParams params;
  RobotModel robot;
  Task task;
  CollisionQuery query;
  double sample_dt;
  Rng rng;
  double radius{1.0};  ///< turning radius [m]
  double v_plan{1.0};  ///< speed along every piece [m/s]
  Vec2 box_lo{0.0, 0.0}, box_hi{0.0, 0.0};  ///< where states are sampled [m]
  std::shared_ptr<DubinsSpace> space;
  ob::SpaceInformationPtr si;
  SpeedChain chain;
  // The plan under way.
  ob::State* start_state{nullptr};
  ob::State* scratch{nullptr};
  double t0{0.0};           ///< its start time [s]
  double t_b{0.0};          ///< moving obstacles are checked up to here [s]
  double v0{0.0};           ///< start speed [m/s]
  double allowed_out{0.0};  ///< how far outside [lo, hi] the start is [m]
  const std::vector<PredictedObstacle>* obstacles{nullptr};
  mutable std::int64_t checks_left{0};  ///< state checks this plan may still make
};

DubinsSearch::DubinsSearch(const OmplParams& params, const RobotModel& robot, const Task& task,
                           const CollisionQuery& query, double sample_dt, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(params, robot, task, query, sample_dt, seed)) {}
DubinsSearch::~DubinsSearch() = default;

double DubinsSearch::turning_radius() const { return impl_->radius; }

SearchStatus DubinsSearch::search(const TrajectoryState& start, const std::vector<PredictedObstacle>& obstacles,
                                  const std::function<bool()>& spend, Trajectory& out, std::vector<Vec2>& waypoints,
                                  SearchStats& stats) {
  return impl_->search(start, obstacles, spend, out, waypoints, stats);
}

}  // namespace ramp::planner
