// Collision checks of a trajectory against predicted obstacles, and the population's
// replacement rule.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/collision_checker.hpp"
#include "planner/planner.hpp"
#include "planner/population.hpp"
#include "planner/rng.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {
/// A trajectory along +x from (0, 0) at 0.3 m/s for `seconds`, starting at t = 0.
Trajectory straight_line(double seconds) {
  TrajectoryState s;
  Trajectory tr;
  tr.reset(s);
  Profile1D p;
  p.reset(0.0, 0.3);
  p.add_phase(seconds, 0.0);
  tr.add_straight(Vec2(0, 0), Vec2(1, 0), p);
  tr.finish(0.1);
  return tr;
}
/// The robot of these tests: a circle of radius 0.2 m.
Footprint circle_robot() {
  Footprint f;
  f.circle = true;
  f.radius = 0.2;
  return f;
}
PredictedObstacle obstacle(double x, double y, double v, double theta, double radius = 0.2) {
  BodyState b;
  b.pose = {x, y, theta};
  b.v = v;
  PredictedObstacle o;
  o.footprint.circle = true;
  o.footprint.radius = radius;
  o.prediction = Prediction(b, PredictionParams{});
  return o;
}
}  // namespace

TEST_CASE("first collision where the circles meet, in the same time step", "[collision]") {
  const Trajectory tr = straight_line(10.0);
  const Footprint robot = circle_robot();
  CollisionQuery q;
  q.robot = &robot;
  // standing at x = 2: centres 0.4 apart when the robot is at x = 1.6, at t = 5.33 s
  const std::vector<PredictedObstacle> obs{obstacle(2.0, 0.0, 0.0, 0.0)};
  const double tc = first_collision(tr, 0.0, 10.0, obs, q);
  CHECK(tc == Approx(5.4).margin(1e-9));  // the first 0.1 s sample past 5.33
  // only up to t_b
  CHECK(std::isinf(first_collision(tr, 0.0, 5.0, obs, q)));
  // a standing obstacle is checked on up to t_b_standing
  CHECK(check_collisions(tr, 0.0, 5.0, 10.0, obs, q).time == Approx(5.4));
  // the margin counts: 0.11 m more collides when the centres are 0.51 apart (x = 1.49, t = 4.97)
  q.margin = 0.11;
  CHECK(first_collision(tr, 0.0, 10.0, obs, q) == Approx(5.0).margin(1e-9));
}

TEST_CASE("a moving obstacle is checked within its prediction's horizon, margin growing", "[collision]") {
  const Trajectory tr = straight_line(20.0);
  const Footprint robot = circle_robot();
  CollisionQuery q;
  q.robot = &robot;
  // coming down the y axis at x = 3 toward the line: at y = 0 after 10 s, beyond the 5 s horizon
  const std::vector<PredictedObstacle> far{obstacle(3.0, 3.0, 0.3, -kPi / 2)};
  CHECK(std::isinf(first_collision(tr, 0.0, 20.0, far, q)));
  // 1.2 m away: meets the robot's x = 3 at 10 s? no: the robot is at x = 1.2 at 4 s, the
  // obstacle at y = 0: gap |3 - x| - 0.4; a margin growing 0.2 m/s reaches it sooner
  const std::vector<PredictedObstacle> near{obstacle(1.5, 1.2, 0.3, -kPi / 2)};
  const double t0 = first_collision(tr, 0.0, 20.0, near, q);
  q.margin_growth = 0.2;
  const double t1 = first_collision(tr, 0.0, 20.0, near, q);
  REQUIRE(std::isfinite(t0));
  CHECK(t1 < t0);
}

TEST_CASE("nothing after the goal region counts, and the clearance is the smallest gap", "[collision]") {
  const Trajectory tr = straight_line(10.0);
  const Footprint robot = circle_robot();
  CollisionQuery q;
  q.robot = &robot;
  q.goal = Vec2(1.0, 0.0);
  q.goal_radius = 0.2;  // reached at x = 0.8, t = 2.67 s
  const std::vector<PredictedObstacle> obs{obstacle(2.0, 0.0, 0.0, 0.0)};
  const CollisionResult r = check_collisions(tr, 0.0, 10.0, 10.0, obs, q);
  CHECK(std::isinf(r.time));
  // closest before the goal region: the sample at x = 0.78 (t = 2.6): gap 2 - 0.78 - 0.4
  CHECK(r.clearance == Approx(2.0 - 0.78 - 0.4).margin(1e-9));
}

TEST_CASE("leaving the world's free space collides, with or without obstacles", "[collision]") {
  const Trajectory tr = straight_line(10.0);
  const Footprint robot = circle_robot();
  CollisionQuery q;
  q.robot = &robot;
  CHECK(std::isinf(first_collision(tr, 0.0, 10.0, {}, q)));
  q.hi = Vec2(1.0, 5.0);  // x = 0.3 t passes 1.0 at t = 3.33 s
  CHECK(first_collision(tr, 0.0, 10.0, {}, q) == Approx(3.4).margin(1e-9));
  const std::vector<PredictedObstacle> far{obstacle(0.0, 3.0, 0.0, 0.0)};
  CHECK(first_collision(tr, 0.0, 10.0, far, q) == Approx(3.4).margin(1e-9));
  CHECK(std::isinf(first_collision(tr, 0.0, 3.3, {}, q)));  // only within [t_a, t_b]
}

TEST_CASE("the robot's centre keeps its footprint, the margin and the edge clearance inside the edges",
          "[collision]") {
  Task t;  // a 3.5 m square with 1 m of free space around it
  t.region_margin = 1.0;
  CentreBox b = centre_bounds(t, 0.2, 0.02, 0.05);
  CHECK(b.lo.isApprox(Vec2(-0.73, -0.73), 1e-12));
  CHECK(b.hi.isApprox(Vec2(4.23, 4.23), 1e-12));
  t.region_margin = 0.0;  // inside walls along the region's border
  b = centre_bounds(t, 0.2, 0.02, 0.05);
  CHECK(b.lo.isApprox(Vec2(0.27, 0.27), 1e-12));
  CHECK(b.hi.isApprox(Vec2(3.23, 3.23), 1e-12));
  t.region_margin = std::numeric_limits<double>::infinity();  // no edges: unbounded
  b = centre_bounds(t, 0.2, 0.02, 0.05);
  CHECK(b.lo.x() == -std::numeric_limits<double>::infinity());
  CHECK(b.hi.y() == std::numeric_limits<double>::infinity());
}

TEST_CASE("replacement: never the best or the kept one, infeasible only for infeasible, fitter than the worst",
          "[population]") {
  std::vector<Member> pop(4);
  for (int i = 0; i < 4; ++i) {
    pop[i].switchable = true;
    pop[i].eval.feasible = i < 2;
    pop[i].eval.cost = i < 2 ? 1.0 + i : 100.0 * i;  // feasible 1, 2; infeasible 200, 300
  }
  Rng rng(5);
  Evaluation good;
  good.feasible = true;
  good.cost = 0.5;
  Evaluation bad;
  bad.feasible = false;
  bad.cost = 150.0;
  Evaluation worse;
  worse.feasible = false;
  worse.cost = 400.0;
  CHECK(best_index(pop) == 0);
  CHECK(worst_index(pop) == 3);
  int hits[4] = {0, 0, 0, 0};
  for (int k = 0; k < 2000; ++k) {
    const int v = replacement_index(pop, good, 0, 1, rng);
    REQUIRE(v >= 0);
    ++hits[v];
    const int w = replacement_index(pop, bad, 0, -1, rng);
    CHECK((w == 2 || w == 3));  // an infeasible child replaces only an infeasible member
  }
  CHECK(hits[0] == 0);  // the best
  CHECK(hits[1] == 0);  // kept (the executing one)
  CHECK(hits[2] > 800);
  CHECK(hits[3] > 800);
  CHECK(replacement_index(pop, worse, 0, -1, rng) == -1);  // not fitter than the least fit
}

TEST_CASE("samples checked directly, or against a table of predicted poses, find what the trajectory's check finds", "[collision]") {
  const Trajectory tr = straight_line(10.0);
  const Footprint robot = circle_robot();
  CollisionQuery q;
  q.robot = &robot;
  q.margin_growth = 0.05;
  const std::vector<PredictedObstacle> obs{obstacle(2.0, 0.0, 0.0, 0.0), obstacle(3.0, 1.0, 0.2, -kPi / 2)};
  std::vector<double> times;
  for (const TrajectoryState& s : tr.samples()) times.push_back(s.t);
  PredictedPoses table;
  table.fill(obs, times);
  REQUIRE(table.times() == times.size());
  CHECK(table.at(30, 1).y == obs[1].prediction.at(3.0).y);
  for (const double t_b : {3.0, 5.0, 9.0}) {
    const CollisionResult a = check_collisions(tr, 0.0, t_b, t_b, obs, q);
    const CollisionResult b = check_collisions(tr.samples_between(0.0, t_b), t_b, t_b, obs, q);
    const CollisionResult c = check_collisions(tr.samples_between(0.0, t_b), table, t_b, t_b, obs, q);
    CHECK(a.time == b.time);
    CHECK(a.clearance == b.clearance);
    CHECK(a.time == c.time);
    CHECK(a.clearance == c.clearance);
  }
}

namespace {
/// The check as first_collision() and check_collisions() define it, sample by sample and
/// obstacle by obstacle, with no broad phase: the reference the broad phase must agree with.
CollisionResult reference_check(const Trajectory& tr, double t_a, double t_b, double t_b_standing,
                                const std::vector<PredictedObstacle>& obstacles, const CollisionQuery& q) {
  CollisionResult r;
  t_b_standing = std::max(t_b, t_b_standing);
  bool first = true;
  double allowed_out = 0.0;
  for (const TrajectoryState& s : tr.samples_between(t_a, t_b_standing)) {
    if (q.goal_radius >= 0.0 && (s.position() - q.goal).squaredNorm() <= q.goal_radius * q.goal_radius) return r;
    const double out = std::max({q.lo.x() - s.x, q.lo.y() - s.y, s.x - q.hi.x(), s.y - q.hi.y()});
    if (first) allowed_out = std::max(0.0, out);
    first = false;
    if (out > allowed_out + 1e-9) {
      r.time = s.t;
      return r;
    }
    for (const PredictedObstacle& o : obstacles) {
      const bool standing = o.prediction.motion() == Prediction::Motion::standing;
      if (standing ? s.t > t_b_standing : (s.t > t_b || s.t > o.prediction.until())) continue;
      const double ahead = standing && s.t > t_b ? 0.0 : s.t - o.prediction.sensed_at();
      double gap = 0.0;
      if (overlaps({s.x, s.y, s.theta}, o, o.prediction.at(s.t), q.margin + q.margin_growth * std::max(0.0, ahead), q,
                   gap)) {
        r.time = s.t;
        return r;
      }
      r.clearance = std::min(r.clearance, gap);
    }
  }
  return r;
}

/// A random trajectory of straight pieces and arcs from (x, y) at t0, at most 12 s.
Trajectory random_trajectory(Rng& rng, double t0) {
  TrajectoryState s;
  s.t = t0;
  s.x = rng.uniform(0.0, 2.0);
  s.y = rng.uniform(0.0, 2.0);
  s.theta = rng.uniform(-kPi, kPi);
  Trajectory tr;
  tr.reset(s);
  const int pieces = 1 + static_cast<int>(rng.below(4));
  for (int i = 0; i < pieces; ++i) {
    const TrajectoryState e = tr.end_state();
    Profile1D p;
    p.reset(0.0, rng.uniform(0.05, 0.5));
    p.add_phase(rng.uniform(0.3, 3.0), rng.uniform(-0.05, 0.1));
    if (rng.below(2) == 0) tr.add_straight(e.position(), Vec2(std::cos(e.theta), std::sin(e.theta)), p);
    else tr.add_arc(e.position(), e.theta, rng.uniform(0.3, 2.0) * (rng.below(2) == 0 ? 1.0 : -1.0), p);
  }
  tr.finish(0.1);
  return tr;
}
}  // namespace

TEST_CASE("the broad phase never disagrees with the check of every sample against every obstacle", "[collision]") {
  Rng rng(20261220);
  Footprint square;
  square.vertices = {Vec2(-0.15, -0.1), Vec2(0.15, -0.1), Vec2(0.15, 0.1), Vec2(-0.15, 0.1)};
  square.radius = std::hypot(0.15, 0.1);
  int collisions = 0, close = 0;
  for (int run = 0; run < 3000; ++run) {
    const double t0 = rng.uniform(0.0, 2.0);
    const Trajectory tr = random_trajectory(rng, t0);
    const Footprint robot = rng.below(2) == 0 ? circle_robot() : square;
    std::vector<PredictedObstacle> obs;
    const int n = static_cast<int>(rng.below(12));
    for (int i = 0; i < n; ++i) {
      // Near a point of the trajectory, standing, slow, straight or turning, sensed a while ago.
      const TrajectoryState near = tr.state_at(rng.uniform(tr.start_time(), tr.end_time()));
      BodyState b;
      b.t = t0 - rng.uniform(0.0, 1.0);
      b.pose = {near.x + rng.uniform(-1.5, 1.5), near.y + rng.uniform(-1.5, 1.5), rng.uniform(-kPi, kPi)};
      const int kind = static_cast<int>(rng.below(4));
      b.v = kind == 0 ? 0.0 : kind == 1 ? 0.005 : rng.uniform(-0.6, 0.6);
      b.w = kind == 3 ? rng.uniform(-1.5, 1.5) : rng.uniform(-0.05, 0.05);
      PredictedObstacle o;
      if (rng.below(3) == 0) o.footprint = square;
      else o.footprint.circle = true, o.footprint.radius = rng.uniform(0.05, 0.4);
      PredictionParams pp;
      pp.horizon = rng.uniform(1.0, 6.0);
      o.prediction = Prediction(b, pp);
      obs.push_back(o);
    }
    CollisionQuery q;
    q.robot = &robot;
    q.margin = rng.uniform(0.0, 0.1);
    q.margin_growth = rng.below(2) == 0 ? 0.0 : rng.uniform(0.0, 0.1);
    q.exact = rng.below(2) == 0;
    const double caps[] = {0.0, 0.1, 0.3, 1.0, std::numeric_limits<double>::infinity()};
    q.clearance_cap = caps[rng.below(5)];
    if (rng.below(2) == 0) {
      q.goal = tr.state_at(rng.uniform(tr.start_time(), tr.end_time() + 2.0)).position();
      q.goal_radius = rng.uniform(0.05, 0.3);
    }
    if (rng.below(2) == 0) {
      q.lo = Vec2(rng.uniform(-3.0, 0.5), rng.uniform(-3.0, 0.5));
      q.hi = Vec2(rng.uniform(1.5, 5.0), rng.uniform(1.5, 5.0));
    }
    PredictionBins bins;
    bins.fill(obs, rng.uniform(0.05, 0.6));
    const double t_a = t0 + rng.uniform(0.0, 1.0), t_b = t_a + rng.uniform(0.0, 6.0);
    const double t_b_standing = t_b + rng.uniform(0.0, 6.0);
    // The checks take samples as they go: give them copies with none taken yet.
    const Trajectory fresh = tr, fresh_too = tr;
    const CollisionResult plain = check_collisions(fresh, t_a, t_b, t_b_standing, obs, q);
    const CollisionResult want = reference_check(tr, t_a, t_b, t_b_standing, obs, q);
    q.bins = &bins;
    const CollisionResult binned = check_collisions(fresh_too, t_a, t_b, t_b_standing, obs, q);
    collisions += std::isfinite(want.time) ? 1 : 0;
    close += want.clearance <= q.clearance_cap ? 1 : 0;
    INFO("run " << run);
    for (const CollisionResult& got : {plain, binned}) {
      REQUIRE(got.time == want.time);  // the same first collision (or none)
      if (want.clearance <= q.clearance_cap) REQUIRE(got.clearance == want.clearance);
      else REQUIRE(got.clearance > q.clearance_cap);
    }
  }
  // The cases exercise both outcomes.
  CHECK(collisions > 300);
  CHECK(close > 300);
}

TEST_CASE("binned predictions hold the predicted centre over any interval", "[collision]") {
  Rng rng(7);
  for (int run = 0; run < 2000; ++run) {
    BodyState b;
    b.t = rng.uniform(0.0, 10.0);
    b.pose = {rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(-kPi, kPi)};
    b.v = rng.below(4) == 0 ? 0.0 : rng.uniform(-1.0, 1.0);
    b.w = rng.below(3) == 0 ? 0.0 : rng.uniform(-2.0, 2.0);
    PredictedObstacle o;
    o.prediction = Prediction(b, PredictionParams{});
    PredictionBins bins;
    bins.fill({o}, rng.uniform(0.05, 1.0));
    const double a = b.t + rng.uniform(-1.0, 7.0), c = a + rng.uniform(0.0, 3.0);
    Vec2 centre;
    double radius = 0.0;
    bins.bound(0, a, c, centre, radius);
    for (int k = 0; k <= 20; ++k) {
      const double t = a + (c - a) * k / 20.0;
      CHECK((o.prediction.centre_at(t) - centre).norm() <= radius + 1e-9);
      CHECK(o.prediction.centre_at(t).x() == o.prediction.at(t).x);
      CHECK(o.prediction.centre_at(t).y() == o.prediction.at(t).y);
    }
  }
}
