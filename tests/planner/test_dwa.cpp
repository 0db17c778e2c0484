// The dynamic window approach (planner/dwa/): the window's bounds and the admissibility test by
// hand, arcs and braking, the objective's normalisation and smoothing, the navigation function,
// and the planner in a small closed loop (a unicycle within the acceleration limits): to the
// goal in about the straight-line time, around an obstacle, within the limits from many random
// states, never NaN, deterministic.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "planner/dwa/arc_rollout.hpp"
#include "planner/dwa/dwa_planner.hpp"
#include "planner/dwa/dynamic_window.hpp"
#include "planner/dwa/navigation_function.hpp"
#include "planner/dwa/objective.hpp"
#include "planner/rng.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Footprint disc(double r) {
  Footprint f;
  f.circle = true;
  f.radius = r;
  return f;
}

RobotModel robot() {
  RobotModel m;
  m.footprint = disc(0.2);
  return m;  // the paper's limits: 0.33 m/s, pi/4 rad/s, 1 m/s^2, pi/2 rad/s^2
}

Task task(Vec2 region, Vec2 goal) {
  Task t;
  t.region = region;
  t.goal = goal;
  t.region_margin = 1.0;
  return t;
}

ObstacleObservation standing_disc(int id, double x, double y, double r = 0.2) {
  ObstacleObservation o;
  o.id = id;
  o.state.pose = {x, y, 0.0};
  o.footprint = disc(r);
  return o;
}

/// A unicycle that reaches the commanded (v, w) within the limits' accelerations.
void step_robot(BodyState& s, const Twist& cmd, const Limits& lim, double dt) {
  s.v += std::clamp(cmd.v - s.v, -lim.a * dt, lim.a * dt);
  s.w += std::clamp(cmd.w - s.w, -lim.alpha * dt, lim.alpha * dt);
  s.pose = arc_pose(s.pose, {s.v, s.w}, dt);
  s.t += dt;
}

struct LoopResult {
  bool reached{false};
  double time{0.0};                          ///< [s]
  double min_gap{kInf};                      ///< smallest centre distance to an obstacle [m]
  std::vector<Twist> commands;
};

/// The executive's cycles at 100 Hz steps: sensing at 15 Hz, planning at 20 Hz, a command
/// every step; obstacles stand.
LoopResult closed_loop(DwaPlanner& p, BodyState s, const std::vector<ObstacleObservation>& obs, double duration) {
  const Limits lim = robot().limits;
  const double dt = 0.01;
  LoopResult r;
  REQUIRE(p.sense(0.0, obs) == Status::ok);
  REQUIRE(p.start(0.0, s) == Status::ok);
  long sense_n = 1, plan_n = 0;
  while (s.t < duration) {
    if (s.t >= sense_n / 15.0 - 1e-9) {
      auto o = obs;
      for (auto& x : o) x.state.t = s.t;
      REQUIRE(p.sense(s.t, o) == Status::ok);
      ++sense_n;
    }
    if (s.t >= plan_n / 20.0 - 1e-9) {
      const Status st = p.plan(s.t, s);
      REQUIRE((st == Status::ok || st == Status::goal_reached));
      ++plan_n;
    }
    const Twist c = p.command(s.t, s);
    r.commands.push_back(c);
    step_robot(s, c, lim, dt);
    for (const auto& o : obs)
      r.min_gap = std::min(r.min_gap, std::hypot(s.pose.x - o.state.pose.x, s.pose.y - o.state.pose.y));
    if (p.goal_reached()) break;
  }
  r.reached = p.goal_reached();
  r.time = s.t;
  return r;
}

BodyState at(double x, double y, double theta, double v = 0.0, double w = 0.0) {
  BodyState s;
  s.pose = {x, y, theta};
  s.v = v;
  s.w = w;
  return s;
}

}  // namespace

TEST_CASE("the dynamic window: reachable within one period, within the speed limits", "[dwa]") {
  const Limits lim;  // a = 1 m/s^2, alpha = pi/2 rad/s^2, v <= 0.33, |w| <= pi/4
  // from (0.2, 0.1) over 0.05 s: v +- 0.05, w +- pi/40
  VelocityWindow win = dynamic_window({0.2, 0.1}, lim, 0.0, 0.05);
  CHECK(win.v_lo == Approx(0.15));
  CHECK(win.v_hi == Approx(0.25));
  CHECK(win.w_lo == Approx(0.1 - kPi / 40));
  CHECK(win.w_hi == Approx(0.1 + kPi / 40));
  // cut by Vs at the top speed, at the slowest speed and at the turn-rate limit
  win = dynamic_window({0.31, -0.76}, lim, 0.0, 0.05);
  CHECK(win.v_lo == Approx(0.26));
  CHECK(win.v_hi == Approx(0.33));
  CHECK(win.w_lo == Approx(-0.785398));
  CHECK(win.w_hi == Approx(-0.76 + kPi / 40));
  win = dynamic_window({0.02, 0.0}, lim, 0.0, 0.05);
  CHECK(win.v_lo == 0.0);
  CHECK(win.v_hi == Approx(0.07));
  // reversing allowed down to v_min; a longer period widens the window
  win = dynamic_window({0.0, 0.0}, lim, -0.1, 0.2);
  CHECK(win.v_lo == Approx(-0.1));
  CHECK(win.v_hi == Approx(0.2));
  CHECK(win.w_hi == Approx(kPi / 10));
  // a current speed beyond the limit gives the limit, never an empty window
  win = dynamic_window({0.5, 0.0}, lim, 0.0, 0.05);
  CHECK(win.v_lo == Approx(0.33));
  CHECK(win.v_hi == Approx(0.33));
}

TEST_CASE("admissible: the robot can brake to rest before the collision", "[dwa]") {
  const Limits lim;
  // v <= sqrt(2 dist a): 0.3 m/s needs 0.045 m
  CHECK(admissible({0.3, 0.0}, 0.08, kInf, lim));   // sqrt(0.16) = 0.4
  CHECK_FALSE(admissible({0.3, 0.0}, 0.04, kInf, lim));  // sqrt(0.08) = 0.283
  // |w| <= sqrt(2 angle alpha): 0.5 rad/s needs 0.0796 rad
  CHECK(admissible({0.0, 0.5}, 0.0, 0.1, lim));    // sqrt(0.314) = 0.56
  CHECK_FALSE(admissible({0.0, -0.5}, 0.0, 0.05, lim));  // sqrt(0.157) = 0.396
  // nothing on the arc; standing still is always admissible
  CHECK(admissible({0.33, 0.785}, kInf, kInf, lim));
  CHECK(admissible({0.0, 0.0}, 0.0, 0.0, lim));
}

TEST_CASE("arcs, braking and rollouts", "[dwa]") {
  const Limits lim;
  Pose p = arc_pose({0, 0, 0}, {0.3, 0.0}, 2.0);
  CHECK(p.x == Approx(0.6));
  CHECK(p.y == Approx(0.0).margin(1e-12));
  // radius 1 m, half a turn: (0, 2), facing -x
  p = arc_pose({0, 0, 0}, {0.5, 0.5}, 2.0 * kPi);
  CHECK(p.x == Approx(0.0).margin(1e-12));
  CHECK(p.y == Approx(2.0));
  CHECK(std::abs(p.theta) == Approx(kPi));
  // a nearly straight arc is as exact as the formula
  p = arc_pose({1, 1, 0.3}, {0.3, 1e-9}, 1.0);
  CHECK(p.x == Approx(1.0 + 0.3 * std::cos(0.3)));
  CHECK(p.y == Approx(1.0 + 0.3 * std::sin(0.3)));
  // braking: v^2 / 2a along the heading, w^2 / 2 alpha turned
  p = braking_pose({0, 0, 0}, {0.33, 0.0}, lim);
  CHECK(p.x == Approx(0.33 * 0.33 / 2.0));
  p = braking_pose({1, 2, 0.5}, {0.0, -0.785398}, lim);
  CHECK(p.x == 1.0);
  CHECK(p.theta == Approx(0.5 - 0.785398 * 0.785398 / (2 * 1.570796)));
  p = braking_pose({1, 2, 0.5}, {0.0, 0.0}, lim);
  CHECK(p.theta == 0.5);
  std::vector<TrajectoryState> r;
  rollout_arc({0, 0, 0}, 3.0, {0.2, 0.1}, 0.1, 20, r);
  REQUIRE(r.size() == 21);
  CHECK(r.front().t == 3.0);
  CHECK(r.back().t == Approx(5.0));
  // the samples are the arc's, at the rollout's times
  std::vector<double> times;
  rollout_times(3.0, 0.1, 20, times);
  REQUIRE(times.size() == r.size());
  for (std::size_t k = 0; k < r.size(); ++k) {
    CHECK(r[k].t == times[k]);
    const Pose q = arc_pose({0, 0, 0}, {0.2, 0.1}, 0.1 * k);
    CHECK(r[k].x == Approx(q.x).margin(1e-12));
    CHECK(r[k].y == Approx(q.y).margin(1e-12));
    CHECK(r[k].theta == Approx(q.theta).margin(1e-12));
  }
  rollout_arc({1, 2, 0.5}, 0.0, {0.3, 0.0}, 0.1, 10, r);  // straight
  CHECK(r.back().x == Approx(1.0 + 0.3 * std::cos(0.5)));
  CHECK(r.back().y == Approx(2.0 + 0.3 * std::sin(0.5)));
}

TEST_CASE("the objective: each term normalised by its sum, the choice the largest", "[dwa]") {
  std::vector<WindowCandidate> g(3);
  const double h[3] = {0.2, 0.5, 0.3};
  for (int j = 0; j < 3; ++j) {
    g[j].admissible = true;
    g[j].heading = h[j];
    g[j].dist = 1.0;
    g[j].velocity = 1.0;
  }
  std::vector<double> scratch;
  // smoothing off: G = h / 1.0 + 1/3 + 1/3
  CHECK(score_window(g, 1, 3, {1.0, 1.0, 1.0, 0}, scratch) == 1);
  CHECK(g[0].score == Approx(0.2 + 2.0 / 3.0));
  CHECK(g[1].score == Approx(0.5 + 2.0 / 3.0));
  // an inadmissible candidate is neither chosen nor in the sums: h / 0.5 now
  g[1].admissible = false;
  CHECK(score_window(g, 1, 3, {1.0, 1.0, 1.0, 0}, scratch) == 2);
  CHECK(g[1].score == 0.0);
  CHECK(g[2].score == Approx(0.3 / 0.5 + 1.0));
  // nothing admissible
  for (auto& c : g) c.admissible = false;
  CHECK(score_window(g, 1, 3, {1.0, 1.0, 1.0, 1}, scratch) == -1);
}

TEST_CASE("sigma keeps the choice away from inadmissible neighbours", "[dwa]") {
  // one speed, four turn rates: [inadmissible, 1.0, 0.9, 0.9] by heading alone (sum 2.8)
  std::vector<WindowCandidate> g(4);
  const double h[4] = {1.0, 1.0, 0.9, 0.9};
  for (int j = 0; j < 4; ++j) {
    g[j].admissible = j > 0;
    g[j].heading = h[j];
  }
  std::vector<double> scratch;
  CHECK(score_window(g, 1, 4, {1.0, 0.0, 0.0, 0}, scratch) == 1);
  // kernel (2 - |dj|) * 2: j = 1 gets (0 * 2 + 4 * 1.0 + 2 * 0.9) / 8 / 2.8, j = 2 gets
  // (2 * 1.0 + 4 * 0.9 + 2 * 0.9) / 8 / 2.8
  CHECK(score_window(g, 1, 4, {1.0, 0.0, 0.0, 1}, scratch) == 2);
  CHECK(g[1].score == Approx((4 * 1.0 + 2 * 0.9) / 8 / 2.8));
  CHECK(g[2].score == Approx((2 * 1.0 + 6 * 0.9) / 8 / 2.8));
  CHECK(g[3].score == Approx(6 * 0.9 / 6 / 2.8));  // the grid's edge is no obstacle
}

TEST_CASE("the navigation function leads around an obstacle, straight to the goal in sight", "[dwa]") {
  NavigationFunction nf;
  const Vec2 lo(-0.5, -0.5), hi(4.5, 4.5), goal(3.5, 2.0);
  nf.build(lo, hi, 0.05, goal, {}, 0.2, 0.1, false);
  REQUIRE(nf.valid());
  Vec2 t;
  REQUIRE(nf.target({0.5, 2.0}, t));
  CHECK(t == goal);
  // octile distance: 3 m straight
  CHECK(nf.cost({0.5, 2.0}) == Approx(3.0).margin(0.06));
  // a disc of 0.6 m at (2, 2): blocked within 0.6 + 0.2 + 0.1 of its centre
  const std::vector<StandingObstacle> wall{{disc(0.6), {2.0, 2.0, 0.0}}};
  nf.build(lo, hi, 0.05, goal, wall, 0.2, 0.1, false);
  REQUIRE(nf.valid());
  CHECK(std::isinf(nf.cost({2.0, 2.5})));
  CHECK(std::isfinite(nf.cost({2.0, 3.0})));
  REQUIRE(nf.target({0.5, 2.0}, t));
  CHECK(t != goal);
  CHECK(std::abs(t.y() - 2.0) > 0.5);  // beside the disc, not through it
  // the way to the target clears the grown disc
  for (double s = 0.0; s <= 1.0; s += 0.01) {
    const Vec2 q = Vec2(0.5, 2.0) + s * (t - Vec2(0.5, 2.0));
    CHECK((q - Vec2(2.0, 2.0)).norm() >= 0.9 - 0.05);
  }
  // longer than straight, shorter than around the far side of the world
  CHECK(nf.cost({0.5, 2.0}) > 3.1);
  CHECK(nf.cost({0.5, 2.0}) < 4.0);
  // from inside the grown disc: the nearest free cell leads on
  REQUIRE(nf.target({2.0, 2.85}, t));
  // a goal inside an obstacle: nothing to offer
  nf.build(lo, hi, 0.05, {2.0, 2.0}, wall, 0.2, 0.1, false);
  CHECK_FALSE(nf.valid());
  CHECK_FALSE(nf.target({0.5, 2.0}, t));
}

TEST_CASE("dwa drives to the goal of a free world in about the straight-line time", "[dwa]") {
  PlannerParams params;
  DwaPlanner p(params, robot(), task({3.5, 3.5}, {3.5, 3.5}));
  const LoopResult r = closed_loop(p, at(0.0, 0.0, kPi / 4), {}, 30.0);
  REQUIRE(r.reached);
  // 4.75 m at 0.33 m/s is 14.39 s, plus 0.17 s of acceleration; dist counts the region's edge,
  // which the start and the goal (corners of the region) are close to: a little slower there
  CHECK(r.time > 14.4);
  CHECK(r.time < 16.0);
  for (const Twist& c : r.commands) CHECK(std::abs(c.w) < 0.1);
  CHECK(p.stats().planning_cycles == p.stats().control_cycles);
  CHECK(p.command(r.time, at(3.5, 3.5, 0.0)).v == 0.0);  // at the goal: stopped
}

TEST_CASE("an obstacle straight ahead: dwa turns away from it and passes", "[dwa]") {
  for (const bool global : {true, false}) {
    PlannerParams params;
    params.dwa.global_path = global;
    DwaPlanner p(params, robot(), task({4.0, 2.0}, {3.5, 1.0}));
    const std::vector<ObstacleObservation> obs{standing_disc(0, 2.0, 1.0)};
    // the first choice, driving at it at full speed from 1 m: the straight arc meets it after
    // (1 - 0.4 - 0.02) / 0.33 = 1.76 s, within the horizon; the chosen one turns away
    BodyState s = at(1.0, 1.0, 0.0, 0.33);
    REQUIRE(p.sense(0.0, obs) == Status::ok);
    REQUIRE(p.start(0.0, s) == Status::ok);
    REQUIRE(p.plan(0.0, s) == Status::ok);
    const Twist c = p.chosen();
    INFO("global_path " << global << ": chosen " << c.v << " m/s, " << c.w << " rad/s");
    CHECK(c.w != 0.0);
    bool straight_is_close = false;
    for (const WindowCandidate& k : p.candidates())
      if (std::abs(k.c.w) < 0.02 && k.c.v > 0.3) straight_is_close = straight_is_close || k.dist < 0.1;
    CHECK(straight_is_close);
    DwaPlanner q(params, robot(), task({4.0, 2.0}, {3.5, 1.0}));
    const LoopResult r = closed_loop(q, at(0.5, 1.0, 0.0), obs, 40.0);
    // without the navigation function an obstacle standing on the line to the goal is DWA's
    // local minimum (Brock and Khatib 1999): what global_path is for
    if (global) CHECK(r.reached);
    CHECK(r.min_gap > 0.4 + 0.02);  // the circles never touched, the margin kept
  }
}

TEST_CASE("dwa commands stay within the limits and finite from many random states", "[dwa][property]") {
  Rng rng(11);
  const RobotModel rm = robot();
  const Limits& lim = rm.limits;
  for (int n = 0; n < 1500; ++n) {
    PlannerParams params;
    params.dwa.v_min = rng.uniform() < 0.3 ? -0.1 : 0.0;
    params.dwa.global_path = rng.uniform() < 0.7;
    params.collision.exact_footprints = rng.uniform() < 0.3;
    DwaPlanner p(params, rm, task({3.5, 3.5}, {rng.uniform(0, 3.5), rng.uniform(0, 3.5)}));
    // any state, speeds a little beyond the limits too (noisy odometry)
    BodyState s = at(rng.uniform(-0.8, 4.3), rng.uniform(-0.8, 4.3), rng.uniform(-kPi, kPi), rng.uniform(-0.15, 0.4),
                     rng.uniform(-1.0, 1.0));
    s.t = rng.uniform(0, 50);
    std::vector<ObstacleObservation> obs;
    const int k = static_cast<int>(rng.below(6));
    for (int i = 0; i < k; ++i) {
      ObstacleObservation o = standing_disc(i, rng.uniform(0, 3.5), rng.uniform(0, 3.5), rng.uniform(0.1, 0.4));
      if (rng.uniform() < 0.6) {
        o.state.v = rng.uniform(-0.33, 0.33);
        o.state.w = rng.uniform(-0.8, 0.8);
        o.state.pose.theta = rng.uniform(-kPi, kPi);
      }
      if (rng.uniform() < 0.3) o.footprint.vertices = {{0.2, -0.1}, {0.2, 0.1}, {-0.2, 0.1}, {-0.2, -0.1}};
      o.state.t = s.t;
      obs.push_back(o);
    }
    REQUIRE(p.sense(s.t, obs) == Status::ok);
    REQUIRE(p.start(s.t, s) == Status::ok);
    const Status st = p.plan(s.t, s);
    REQUIRE((st == Status::ok || st == Status::goal_reached));
    const Twist c = p.command(s.t, s);
    std::ostringstream what;
    what << "case " << n << ": state (" << s.pose.x << ", " << s.pose.y << ", " << s.pose.theta << ") v " << s.v
         << " w " << s.w << ", " << k << " obstacles: command " << c.v << ", " << c.w;
    INFO(what.str());
    REQUIRE(std::isfinite(c.v));
    REQUIRE(std::isfinite(c.w));
    CHECK(std::abs(c.v) <= lim.v + 1e-12);
    CHECK(std::abs(c.w) <= lim.w + 1e-12);
    CHECK(c.v >= params.dwa.v_min - 1e-12);
    if (st == Status::goal_reached) continue;
    // reachable within one period at the accelerations (from a state within the limits)
    const double period = params.dwa.control_period;
    if (std::abs(s.v) <= lim.v && s.v >= params.dwa.v_min) CHECK(std::abs(c.v - s.v) <= lim.a * period + 1e-12);
    if (std::abs(s.w) <= lim.w) CHECK(std::abs(c.w - s.w) <= lim.alpha * period + 1e-12);
  }
}

TEST_CASE("dwa is deterministic and refuses bad input", "[dwa]") {
  PlannerParams params;
  const std::vector<ObstacleObservation> obs{standing_disc(0, 2.0, 1.0), standing_disc(1, 2.8, 1.5, 0.15)};
  DwaPlanner a(params, robot(), task({4.0, 2.0}, {3.5, 1.0}));
  DwaPlanner b(params, robot(), task({4.0, 2.0}, {3.5, 1.0}));
  const LoopResult ra = closed_loop(a, at(0.5, 1.0, 0.0), obs, 40.0);
  const LoopResult rb = closed_loop(b, at(0.5, 1.0, 0.0), obs, 40.0);
  REQUIRE(ra.commands.size() == rb.commands.size());
  for (std::size_t i = 0; i < ra.commands.size(); ++i) {
    REQUIRE(ra.commands[i].v == rb.commands[i].v);
    REQUIRE(ra.commands[i].w == rb.commands[i].w);
  }
  DwaPlanner c(params, robot(), task({4.0, 2.0}, {3.5, 1.0}));
  CHECK(c.plan(0.0, at(0.5, 1.0, 0.0)) == Status::no_trajectory);
  CHECK(c.command(0.0, at(0.5, 1.0, 0.0)).v == 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(c.start(nan, at(0.5, 1.0, 0.0)) == Status::invalid_input);
  CHECK(c.start(0.0, at(nan, 1.0, 0.0)) == Status::invalid_input);
  REQUIRE(c.start(0.0, at(0.5, 1.0, 0.0)) == Status::ok);
  auto bad = obs;
  bad[1].state.v = nan;
  CHECK(c.sense(0.1, bad) == Status::invalid_input);
  CHECK(c.plan(0.1, at(0.5, 1.0, nan)) == Status::invalid_input);
  CHECK(c.control(0.1, at(0.5, 1.0, 0.0)) == Status::ok);
  CHECK(std::isinf(c.next_control_time()));
  // near the goal: goal reached, standing
  CHECK(c.plan(0.2, at(3.45, 1.05, 0.0, 0.3)) == Status::goal_reached);
  CHECK(c.goal_reached());
  CHECK(c.command(0.2, at(3.45, 1.05, 0.0, 0.3)).v == 0.0);
}

TEST_CASE("dwa's snapshot: the chosen rollout, candidates of the window, the predictions", "[dwa]") {
  PlannerParams params;
  DwaPlanner p(params, robot(), task({4.0, 2.0}, {3.5, 1.0}));
  ObstacleObservation moving = standing_disc(0, 2.5, 0.5);
  moving.state.v = 0.3;
  moving.state.pose.theta = kPi / 2;
  const BodyState s = at(0.5, 1.0, 0.0, 0.2);
  REQUIRE(p.sense(0.0, {moving, standing_disc(1, 2.0, 1.6)}) == Status::ok);
  REQUIRE(p.start(0.0, s) == Status::ok);
  REQUIRE(p.plan(0.0, s) == Status::ok);
  Snapshot snap;
  p.snapshot(snap);
  REQUIRE(snap.best >= 0);
  REQUIRE(snap.population.size() >= 2);
  CHECK(snap.executing.id == snap.population[snap.best].id);
  // the horizon (1.5 s) every 0.1 s from where the robot stands
  REQUIRE(snap.executing.points.size() == 16);
  CHECK(snap.executing.points.front() == Vec2(0.5, 1.0));
  const Twist c = p.chosen();
  const Pose end = arc_pose(s.pose, c, params.dwa.horizon);
  CHECK(snap.executing.points.back().x() == Approx(end.x));
  REQUIRE(snap.predictions.size() == 2);
  CHECK(snap.predictions[0].back().y() == Approx(0.5 + 0.3 * 5.0));  // 5 s of prediction
  CHECK(snap.predictions[1].back() == Vec2(2.0, 1.6));
}
