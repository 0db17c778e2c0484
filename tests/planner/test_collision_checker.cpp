// Collision checks of a trajectory against predicted obstacles, and the population's
// replacement rule.

#include <catch2/catch.hpp>

#include <cmath>

#include "planner/collision_checker.hpp"
#include "planner/population.hpp"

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
