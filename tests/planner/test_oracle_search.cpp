// The oracle's search (planner/oracle/oracle_search.hpp) on hand-made futures, with expected
// times computed by hand: an empty world (the analytic minimum), an obstacle crossing the
// straight line (wait behind it in a corridor, detour in the open), a doorway that opens
// later, goals that cannot be reached (status none, no hang) and a budget that runs out.
// Every plan is checked on its own: the robot's limits at every step, forward only, the goal
// reached, and (independently of the search) no obstacle within the margin.
//
// The numbers the expectations use, for the paper's limits (v 0.33 m/s, a 1 m/s^2) and a
// physics step of 0.01 s: from rest, the world's drive reaches v_max after 33 steps having
// covered 0.01 * 0.01 * (1 + ... + 33) = 0.0561 m, so a robot at rest at x_s that starts at t_s
// is afterwards on the line x = x_s + 0.0561 + v_max (t - t_s - 0.33), i.e.
// x = v_max t + b(t_s) with b(t_s) = x_s - 0.0528 - v_max t_s.

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "planner/oracle/oracle_search.hpp"
#include "planner/oracle/static_distance.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

constexpr double kDt = 0.01;
constexpr double kV = 0.33;

Footprint circle(double r) {
  Footprint f;
  f.circle = true;
  f.radius = r;
  return f;
}

Footprint box(double w, double h) {
  Footprint f;
  f.vertices = {Vec2(-w / 2, -h / 2), Vec2(w / 2, -h / 2), Vec2(w / 2, h / 2), Vec2(-w / 2, h / 2)};
  f.radius = std::hypot(w / 2, h / 2);
  return f;
}

Footprint octagon(double r) {
  Footprint f;
  for (int k = 0; k < 8; ++k) {
    const double a = (22.5 + 45.0 * k) * kPi / 180.0;
    f.vertices.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  f.radius = r;
  return f;
}

/// A future of `duration` seconds: obstacle i at step k is at pose(i, k).
ObstacleFuture make_future(double duration, const std::vector<Footprint>& shapes,
                           const std::function<Pose(int, int)>& pose) {
  ObstacleFuture f;
  f.dt = kDt;
  f.step_count = static_cast<int>(std::lround(duration / kDt)) + 1;
  f.footprints = shapes;
  for (int k = 0; k < f.step_count; ++k)
    for (int i = 0; i < static_cast<int>(shapes.size()); ++i) f.poses.push_back(pose(i, k));
  return f;
}

RobotModel robot(const Footprint& f) {
  RobotModel r;
  r.footprint = f;
  return r;
}

BodyState at_rest(double x, double y, double theta) {
  BodyState s;
  s.pose = {x, y, theta};
  return s;
}

/// A corridor along x just wide enough for a circle of radius 0.2 kept 0.01 m (the default
/// margin) from its walls: the robot's centre stays on its middle line y = kMid (within 1 um),
/// it can neither turn off that line nor go around anything.
constexpr double kMid = 0.2 + 0.01 + 1e-6;

Task corridor_task(double length) {
  Task t;
  t.region = Vec2(length, 2 * kMid);
  t.region_margin = 0.0;
  t.goal = Vec2(length - 0.5, kMid);
  t.goal_tolerance = 0.2;
  return t;
}

/// The plan on its own: starts at `start`, one state per step, within the limits, forward
/// only, the goal reached exactly at goal_step, clear of every obstacle by the margin.
void check_plan(const OracleResult& r, const ObstacleFuture& fut, const RobotModel& rb, const Task& task,
                const BodyState& start, double margin) {
  REQUIRE(r.status == OracleStatus::found);
  REQUIRE(r.states.size() == r.targets.size() + 1);
  REQUIRE(r.goal_step < static_cast<int>(r.states.size()));
  CHECK(r.time_to_goal == Approx(r.goal_step * kDt));
  CHECK(r.states[0].x == start.pose.x);
  CHECK(r.states[0].y == start.pose.y);
  const Limits& lim = rb.limits;
  for (int k = 1; k <= r.goal_step; ++k) {
    const DriveState& a = r.states[k - 1];
    const DriveState& b = r.states[k];
    INFO("step " << k);
    REQUIRE(b.v >= -1e-12);
    REQUIRE(b.v <= lim.v + 1e-12);
    REQUIRE(std::abs(b.w) <= lim.w + 1e-12);
    REQUIRE(std::abs(b.v - a.v) <= lim.a * kDt + 1e-12);
    REQUIRE(std::abs(b.w - a.w) <= lim.alpha * kDt + 1e-12);
    // no sideways motion: the step goes along the heading it began with
    REQUIRE(std::abs(-(b.x - a.x) * std::sin(a.theta) + (b.y - a.y) * std::cos(a.theta)) < 1e-12);
    const double to_goal = std::hypot(b.x - task.goal.x(), b.y - task.goal.y());
    if (k < r.goal_step) REQUIRE(to_goal > task.goal_tolerance);
    for (int i = 0; i < fut.count(); ++i) {
      const Pose& o = fut.pose(k, i);
      const Footprint& f = fut.footprints[i];
      const double gap = f.circle ? std::hypot(b.x - o.x, b.y - o.y) - f.radius - rb.footprint.radius
                                  : distance_to_footprint({b.x, b.y}, f, o) - rb.footprint.radius;
      REQUIRE(gap >= margin - 1e-9);  // circle robots only in these cases
    }
  }
  const DriveState& g = r.states[r.goal_step];
  CHECK(std::hypot(g.x - task.goal.x(), g.y - task.goal.y()) <= task.goal_tolerance);
}

}  // namespace

TEST_CASE("oracle: in an empty world the time is the analytic minimum", "[oracle]") {
  // The paper's start and goal: accelerate at a to v_max along the straight line to the goal circle.
  Task task;
  task.region = Vec2(3.5, 3.5);
  task.region_margin = 1.0;
  task.goal = Vec2(3.5, 3.5);
  task.goal_tolerance = 0.2;
  const BodyState start = at_rest(0.0, 0.0, kPi / 4);
  const ObstacleFuture fut = make_future(60.0, {}, {});
  const RobotModel rb = robot(octagon(0.2));
  const double analytic = (std::hypot(3.5, 3.5) - 0.2) / kV + kV / (2 * 1.0);  // 14.558 s
  const OracleResult r = oracle_search(fut, rb, task, start, OracleParams{});
  check_plan(r, fut, rb, task, start, 0.0);
  CHECK(std::abs(r.time_to_goal - analytic) <= kDt);
  CHECK(r.expanded < 1000);

  SECTION("and along any other line, from another start") {
    task.goal = Vec2(0.5, 3.0);
    const BodyState s2 = at_rest(3.0, 0.5, std::atan2(2.5, -2.5));
    const OracleResult r2 = oracle_search(fut, rb, task, s2, OracleParams{});
    check_plan(r2, fut, rb, task, s2, 0.0);
    CHECK(std::abs(r2.time_to_goal - ((std::hypot(2.5, 2.5) - 0.2) / kV + kV / 2)) <= kDt);
  }
  SECTION("the same search twice gives the same plan") {
    const OracleResult again = oracle_search(fut, rb, task, start, OracleParams{});
    REQUIRE(again.states.size() == r.states.size());
    for (std::size_t k = 0; k < r.states.size(); ++k) {
      CHECK(again.states[k].x == r.states[k].x);
      CHECK(again.states[k].theta == r.states[k].theta);
    }
    CHECK(again.expanded == r.expanded);
  }
}

namespace {

/// A disc of radius 0.2 crossing the line y = y_line upward at u = 0.5 m/s over x = 2, placed
/// so that a robot starting at rest from x = 0.5 at t = 1.5 s passes right behind it, 2 mm
/// clear. Robot (circle 0.2) and obstacle are both on the line's side of their contact when
/// (x - 2)^2 + u^2 (t - t_c)^2 = D^2, D = 0.2 + 0.2 + margin, an ellipse in (t, x); the
/// lines x = v_max t + b tangent to it behind the obstacle have
/// b = 2 - v_max t_c - D sqrt(1 + (v_max / u)^2). Choosing t_c so that this b is b(1.5) + 0.002
/// makes "wait until 1.5 s, then full speed" the fastest way past it on the line.
struct Crossing {
  double u{0.5};
  double d{0.41};
  double b_wait{0.5 - 0.0528 - kV * 1.5};  // b(1.5)
  double t_c{(2.0 - (b_wait + 0.002) - d * std::sqrt(1 + (kV / u) * (kV / u))) / kV};

  ObstacleFuture future(double y_line) const {
    const double y0 = y_line - u * t_c;
    return make_future(40.0, {circle(0.2)}, [=](int, int k) { return Pose{2.0, y0 + u * k * kDt, kPi / 2}; });
  }
  /// On the line: from b_wait to the goal circle's edge at x = 3.3.
  double t_wait() const { return (3.3 - b_wait) / kV; }  // 10.145 s
};

}  // namespace

TEST_CASE("oracle: an obstacle crossing the line: it waits where it cannot go around", "[oracle]") {
  const Crossing c;
  const Task task = corridor_task(4.0);
  const BodyState start = at_rest(0.5, kMid, 0.0);
  const ObstacleFuture fut = c.future(kMid);
  const RobotModel rb = robot(circle(0.2));
  const OracleResult r = oracle_search(fut, rb, task, start, OracleParams{});
  check_plan(r, fut, rb, task, start, 0.01);
  CHECK(std::abs(r.time_to_goal - c.t_wait()) <= kDt);
  // it waits: stands still for at least a primitive before the obstacle has passed
  int standing = 0, longest = 0;
  for (int k = 1; k <= r.goal_step && r.states[k].x < 2.0; ++k) {
    standing = r.states[k].v == 0.0 ? standing + 1 : 0;
    longest = std::max(longest, standing);
  }
  CHECK(longest >= 50);
  // Straight on at full speed it would have met the obstacle: b(0) + v_max t_c is at x = 2.
  CHECK(std::abs(0.5 - 0.0528 + kV * c.t_c - 2.0) < 0.41);
}

TEST_CASE("oracle: an obstacle crossing the line: it goes around where that is faster", "[oracle]") {
  const Crossing c;
  Task task;
  task.region = Vec2(4.0, 4.0);
  task.region_margin = 1.0;
  task.goal = Vec2(3.5, 2.0);
  task.goal_tolerance = 0.2;
  const BodyState start = at_rest(0.5, 2.0, 0.0);
  const ObstacleFuture fut = c.future(2.0);
  const RobotModel rb = robot(circle(0.2));
  const OracleResult r = oracle_search(fut, rb, task, start, OracleParams{});
  check_plan(r, fut, rb, task, start, 0.01);
  const double straight = (3.0 - 0.2) / kV + kV / 2;  // 8.650 s, through the obstacle
  // Waiting behind it on the line (10.145 s, still possible here) is beaten by a detour by
  // more than half a second, and nothing beats the straight line.
  CHECK(r.time_to_goal >= straight - kDt);
  CHECK(r.time_to_goal < c.t_wait() - 0.5);
  double off_line = 0.0;
  for (int k = 0; k <= r.goal_step; ++k) off_line = std::max(off_line, std::abs(r.states[k].y - 2.0));
  CHECK(off_line > 0.05);
}

TEST_CASE("oracle: a doorway that opens later: it arrives at full speed as the door opens", "[oracle]") {
  // A door (0.2 x 1.0) across the corridor at x = 2 until step 476 (t = 4.76 s), gone from step
  // 477. A robot (circle 0.2, margin 0.01) must keep its centre at x <= 2 - 0.1 - 0.21 = 1.69
  // while the door stands. Started at t_s = 1.0 s it is on x = v_max t + b(1.0): at 1.688 m
  // at 4.76 s (2 mm clear) and 1.691 m at 4.77 s, just as the door is gone; any start of the
  // lattice before it is ahead by 0.08 m or more and would hit the door, so the time is
  // (3.3 - b(1.0)) / v_max.
  const Task task = corridor_task(4.0);
  const BodyState start = at_rest(0.5, kMid, 0.0);
  const ObstacleFuture fut = make_future(40.0, {box(0.2, 1.0)}, [](int, int k) {
    return k <= 476 ? Pose{2.0, kMid, 0.0} : Pose{2.0, 100.0, 0.0};
  });
  const RobotModel rb = robot(circle(0.2));
  const OracleResult r = oracle_search(fut, rb, task, start, OracleParams{});
  check_plan(r, fut, rb, task, start, 0.01);
  const double b = 0.5 - 0.0528 - kV * 1.0;
  CHECK(std::abs(r.time_to_goal - (3.3 - b) / kV) <= kDt);  // 9.645 s
  CHECK(r.states[476].x <= 1.69);
  CHECK(r.states[476].v == Approx(kV));

  SECTION("a door that never opens: none") {
    const ObstacleFuture shut = make_future(40.0, {box(0.2, 1.0)}, [](int, int) { return Pose{2.0, kMid, 0.0}; });
    const OracleResult n = oracle_search(shut, rb, task, start, OracleParams{});
    CHECK(n.status == OracleStatus::none);
    CHECK(n.expanded == 0);  // the grid of what never moves already says so
  }
}

TEST_CASE("oracle: no solution: none, without a hang", "[oracle]") {
  Task task;
  task.region = Vec2(4.0, 4.0);
  task.region_margin = 1.0;
  task.goal = Vec2(3.0, 3.0);
  task.goal_tolerance = 0.2;
  const BodyState start = at_rest(0.5, 0.5, 0.0);
  const RobotModel rb = robot(octagon(0.2));

  SECTION("the goal walled in by four static boxes") {
    const std::vector<Pose> walls = {{3.0, 3.6, 0.0}, {3.0, 2.4, 0.0}, {2.4, 3.0, kPi / 2}, {3.6, 3.0, kPi / 2}};
    const ObstacleFuture fut = make_future(60.0, std::vector<Footprint>(4, box(1.4, 0.1)),
                                           [&](int i, int) { return walls[i]; });
    const OracleResult r = oracle_search(fut, rb, task, start, OracleParams{});
    CHECK(r.status == OracleStatus::none);
    CHECK(r.states.empty());
  }
  SECTION("a goal too far for the run's duration: the search runs out of states") {
    const ObstacleFuture fut = make_future(3.0, {}, {});  // 3.5 m away, 3 s to go
    const OracleResult r = oracle_search(fut, rb, task, start, OracleParams{});
    CHECK(r.status == OracleStatus::none);
    CHECK(r.expanded > 0);
  }
  SECTION("a search that gives up: budget") {
    const Crossing c;
    OracleParams p;
    p.max_expansions = 20;
    const OracleResult r = oracle_search(c.future(2.0), robot(circle(0.2)), task, start, p);
    CHECK(r.status == OracleStatus::budget);
    CHECK(r.expanded == 20);
  }
}

TEST_CASE("oracle: distances around what never moves are lower bounds", "[oracle]") {
  // A wall 0.2 x 2 at x = 2 between p = (1, 2) and a goal at (3, 2) (tolerance 0.2), a circle
  // robot of 0.2, margin 0.01: the wall grown by 0.21 spans y in [0.79, 3.21]. The polyline
  // (1, 2) - (1.48, 3.22) - (2.52, 3.22) - goal circle is collision-free and 3.462 m long;
  // the straight line is 1.8 m.
  const FixedObstacle wall{box(0.2, 2.0), {2.0, 2.0, 0.0}};
  const StaticDistance g({wall}, Vec2(-1, -1), Vec2(5, 5), 0.2, 0.01, Vec2(3, 2), 0.2, 0.05);
  const double lb = g.lower_bound(Vec2(1, 2));
  CHECK(lb > 1.8 + 0.5);
  CHECK(lb <= 2 * std::hypot(0.48, 1.22) + 1.04 - 0.2);
  CHECK(g.lower_bound(Vec2(3, 2)) == 0.0);
  CHECK(std::isinf(g.lower_bound(Vec2(2.0, 2.0))));  // inside the wall

  CHECK(inscribed_radius(octagon(0.2)) == Approx(0.2 * std::cos(kPi / 8)));
  CHECK(distance_to_footprint(Vec2(0, 0), box(1, 1), {0.0, 0.0, 0.3}) == 0.0);
  CHECK(distance_to_footprint(Vec2(2, 0), box(1, 1), {0.0, 0.0, 0.0}) == Approx(1.5));
}
