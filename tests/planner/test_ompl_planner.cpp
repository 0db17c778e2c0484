// The OMPL baseline (planner/ompl/): its search on a Dubins space (a path to the goal within the
// limits, around what stands on the line), its replanning when a prediction crosses the path,
// its determinism per seed; and, in a build without OMPL, the registry entry that explains.

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <sstream>

#include "planner/registry.hpp"
#ifdef RAMP_HAVE_OMPL
#include "planner/ompl/dubins_search.hpp"
#endif

using namespace ramp;
using namespace ramp::planner;

namespace {

Footprint disc(double r) {
  Footprint f;
  f.circle = true;
  f.radius = r;
  return f;
}

PlannerSetup paper_setup(std::uint64_t seed = 1) {
  PlannerSetup s;
  s.params.mode = "ompl";
  s.robot.footprint = disc(0.2);
  s.task.region = Vec2(3.5, 3.5);
  s.task.goal = Vec2(3.5, 3.5);
  s.task.region_margin = 1.0;
  s.seed = seed;
  return s;
}

#ifdef RAMP_HAVE_OMPL  // what the runs of the planner below need
BodyState at(double t, double x, double y, double theta, double v = 0.0, double w = 0.0) {
  BodyState b;
  b.t = t;
  b.pose = {x, y, theta};
  b.v = v;
  b.w = w;
  return b;
}

ObstacleObservation obstacle(int id, const BodyState& s, double r = 0.2) { return {id, s, disc(r)}; }

double report(const Planner& p, const std::string& key) {
  std::vector<ReportField> f;
  p.report(f);
  for (const auto& x : f)
    if (x.key == key) return x.number;
  FAIL("no report field " << key);
  return 0.0;
}

/// A differential drive that reaches each command within its acceleration limits.
struct Base {
  BodyState s;
  void step(const Twist& cmd, const Limits& lim, double dt) {
    s.v += std::clamp(cmd.v - s.v, -lim.a * dt, lim.a * dt);
    s.w += std::clamp(cmd.w - s.w, -lim.alpha * dt, lim.alpha * dt);
    s.pose.x += s.v * std::cos(s.pose.theta) * dt;
    s.pose.y += s.v * std::sin(s.pose.theta) * dt;
    s.pose.theta = wrap_angle(s.pose.theta + s.w * dt);
    s.t += dt;
  }
};

/// Drive a planner as the lockstep executive does (sensing 15 Hz, planning 20 Hz, control when
/// due, a command every 0.01 s) until the goal or t_end; every command is checked.
struct Drive {
  bool goal{false};
  double t_goal{0.0};
  int bad_commands{0};
};
Drive drive(Planner& p, const PlannerSetup& s, const std::function<std::vector<ObstacleObservation>(double)>& world,
            double t_end) {
  Base base;
  base.s = at(0.0, 0.0, 0.0, 0.785398);
  Drive d;
  REQUIRE(p.sense(0.0, world(0.0)) != Status::invalid_input);
  REQUIRE(p.start(0.0, base.s) == Status::ok);
  long n_sense = 1, n_plan = 0;
  const Limits& lim = s.robot.limits;
  for (long k = 0; k * 0.01 < t_end; ++k) {
    const double t = k * 0.01;
    if (t >= n_sense / 15.0 - 1e-9) {
      REQUIRE(p.sense(t, world(t)) != Status::invalid_input);
      ++n_sense;
    }
    if (t >= n_plan / 20.0 - 1e-9) {
      REQUIRE(p.plan(t, base.s) != Status::invalid_input);
      ++n_plan;
    }
    if (t >= p.next_control_time() - 1e-9) REQUIRE(p.control(t, base.s) != Status::invalid_input);
    const Twist c = p.command(t, base.s);
    if (!std::isfinite(c.v) || !std::isfinite(c.w) || std::abs(c.v) > lim.v * (1 + 1e-9) ||
        std::abs(c.w) > lim.w * (1 + 1e-9) || c.v < -1e-9)
      ++d.bad_commands;
    if (p.goal_reached()) {
      d.goal = true;
      d.t_goal = t;
      return d;
    }
    base.step(c, lim, 0.01);
  }
  return d;
}


#endif  // RAMP_HAVE_OMPL
}  // namespace

TEST_CASE("the ompl planner is registered, in a build without OMPL it explains", "[planner][ompl]") {
  const PlannerEntry* e = find_planner("ompl");
  REQUIRE(e != nullptr);
  CHECK_FALSE(e->clairvoyant);
#ifdef RAMP_HAVE_OMPL
  CHECK(e->make);
  CHECK(e->unavailable.empty());
#else
  CHECK_FALSE(e->make);
  CHECK(e->unavailable.find("without OMPL") != std::string::npos);
  CHECK(e->unavailable.find("libompl-dev") != std::string::npos);
  CHECK(e->unavailable.find("scripts/setup.sh") != std::string::npos);
  CHECK_THROWS_WITH(make_planner(paper_setup()), Catch::Contains("not available") && Catch::Contains("libompl-dev"));
#endif
}

#ifdef RAMP_HAVE_OMPL

namespace {

/// The search of the `ompl` planner, with its defaults, on the paper's square.
struct SearchFixture {
  PlannerSetup s = paper_setup();
  CollisionQuery q;
  SearchFixture() {
    q.robot = &s.robot.footprint;
    q.margin = s.params.ompl.safety_margin;
    q.margin_growth = s.params.ompl.margin_growth;
    q.goal = s.task.goal;
    q.goal_radius = s.task.goal_tolerance;
    const double m = 1.0 - 0.2 - q.margin - s.params.ompl.edge_clearance;
    q.lo = Vec2(-m, -m);
    q.hi = Vec2(3.5 + m, 3.5 + m);
  }
  SearchStatus run(const std::vector<PredictedObstacle>& obstacles, Trajectory& out, std::uint64_t seed = 1,
                   const TrajectoryState* from = nullptr) {
    DubinsSearch search(s.params.ompl, s.robot, s.task, q, 0.05, seed);
    TrajectoryState start;
    start.theta = 0.785398;
    if (from) start = *from;
    long left = s.params.ompl.iterations;
    std::vector<Vec2> waypoints;
    SearchStats st;
    return search.search(start, obstacles, [&] { return left-- > 0; }, out, waypoints, st);
  }
};

/// Every sample within the limits, moving forward, continuous, the turn rate of an arc of the
/// turning radius at most; the trajectory ends at rest at the goal.
void check_drivable(const Trajectory& tr, const Limits& lim, double radius, const Vec2& goal) {
  const auto& ss = tr.samples();
  REQUIRE(ss.size() > 2);
  for (std::size_t i = 0; i < ss.size(); ++i) {
    const TrajectoryState& s = ss[i];
    INFO("sample " << i << " at t = " << s.t);
    CHECK(std::isfinite(s.x + s.y + s.theta + s.v + s.w));
    CHECK(s.v >= -1e-9);
    CHECK(s.v <= lim.v + 1e-9);
    CHECK(std::abs(s.w) <= lim.w + 1e-9);
    CHECK(std::abs(s.a) <= lim.a + 1e-9);
    CHECK(std::abs(s.w) * radius <= s.v + 1e-9);  // |curvature| <= 1 / radius
    if (i > 0) CHECK((s.position() - ss[i - 1].position()).norm() <= lim.v * (s.t - ss[i - 1].t) + 1e-9);
  }
  CHECK((ss.back().position() - goal).norm() < 1e-6);
  CHECK(std::abs(ss.back().v) < 1e-9);
}

}  // namespace

TEST_CASE("ompl search: in a free world, the straight line to the goal at full speed", "[planner][ompl]") {
  SearchFixture f;
  Trajectory tr;
  REQUIRE(f.run({}, tr) == SearchStatus::found);
  const double radius = 0.33 / 0.785398;
  check_drivable(tr, f.s.robot.limits, radius, f.s.task.goal);
  // The robot faces the goal: reduceVertices joins start and goal, and the goal takes the
  // heading of the straight arrival. 4.95 m at 0.33 m/s, 0.33 s more to speed up and slow down
  // at 1 m/s^2.
  const double length = std::hypot(3.5, 3.5);
  CHECK(tr.duration() == Approx(length / 0.33 + 0.33).epsilon(1e-6));
  for (const Segment& g : tr.segments()) CHECK(g.type == SegmentType::straight);
}

TEST_CASE("ompl search: facing away, the path turns at the turning radius, never backs up", "[planner][ompl]") {
  SearchFixture f;
  Trajectory tr;
  TrajectoryState start;
  start.x = 1.0;
  start.y = 1.0;
  start.theta = -2.356194;  // facing the start corner, away from the goal
  REQUIRE(f.run({}, tr, 1, &start) == SearchStatus::found);
  const double radius = 0.33 / 0.785398;
  check_drivable(tr, f.s.robot.limits, radius, f.s.task.goal);
  bool arc = false;
  for (const Segment& g : tr.segments())
    if (g.type == SegmentType::arc) {
      arc = true;
      CHECK(std::abs(g.curvature) == Approx(1.0 / radius));
    }
  CHECK(arc);
  // Longer than the straight line: the turn of at least 135 degrees comes first.
  const double straight = std::hypot(2.5, 2.5);
  CHECK(tr.duration() > straight / 0.33 + 0.75 * kPi * radius / 0.33 - 1.0);
}

TEST_CASE("ompl search: a static obstacle on the line, the path goes around it", "[planner][ompl]") {
  SearchFixture f;
  std::vector<PredictedObstacle> obs{{disc(0.3), Prediction(at(0.0, 1.75, 1.75, 0.0), PredictionParams{})}};
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    INFO("seed " << seed);
    Trajectory tr;
    REQUIRE(f.run(obs, tr, seed) == SearchStatus::found);
    check_drivable(tr, f.s.robot.limits, 0.33 / 0.785398, f.s.task.goal);
    double closest = 1e9;
    for (const TrajectoryState& s : tr.samples()) closest = std::min(closest, (s.position() - Vec2(1.75, 1.75)).norm());
    // Clear of the footprints and the margin (which grows with the time it is reached).
    CHECK(closest >= 0.2 + 0.3 + f.q.margin);
    CHECK(tr.duration() > std::hypot(3.5, 3.5) / 0.33 + 0.33);
  }
}

TEST_CASE("ompl search: no path while the goal is occupied, a start inside an obstacle is reported", "[planner][ompl]") {
  SearchFixture f;
  Trajectory tr;
  // Standing on the goal, wider than the goal tolerance: every goal state collides.
  std::vector<PredictedObstacle> on_goal{{disc(0.3), Prediction(at(0.0, 3.5, 3.5, 0.0), PredictionParams{})}};
  CHECK(f.run(on_goal, tr) == SearchStatus::no_path);
  std::vector<PredictedObstacle> on_robot{{disc(0.3), Prediction(at(0.0, 0.3, 0.3, 0.0), PredictionParams{})}};
  CHECK(f.run(on_robot, tr) == SearchStatus::invalid_start);
}

TEST_CASE("ompl search: the same seed gives the same path, another seed another", "[planner][ompl]") {
  SearchFixture f;
  std::vector<PredictedObstacle> obs{{disc(0.3), Prediction(at(0.0, 1.75, 1.75, 0.0), PredictionParams{})}};
  const auto knots = [&](std::uint64_t seed) {
    Trajectory tr;
    REQUIRE(f.run(obs, tr, seed) == SearchStatus::found);
    std::ostringstream o;
    o.precision(17);
    for (const TrajectoryState& s : tr.samples()) o << s.x << ' ' << s.y << ' ' << s.theta << ' ' << s.v << '\n';
    return o.str();
  };
  const std::string a = knots(7);
  CHECK(knots(7) == a);
  bool differs = false;
  for (std::uint64_t seed = 8; seed < 12 && !differs; ++seed) differs = knots(seed) != a;
  CHECK(differs);
}

TEST_CASE("ompl planner: in a free world it drives to the goal, commands within the limits", "[planner][ompl]") {
  const PlannerSetup s = paper_setup();
  auto p = make_planner(s);
  const Drive d = drive(*p, s, [](double) { return std::vector<ObstacleObservation>{}; }, 40.0);
  CHECK(d.goal);
  CHECK(d.bad_commands == 0);
  // The straight drive of 4.95 m, less the goal tolerance, at 0.33 m/s: about 14.4 s.
  CHECK(d.t_goal == Approx((std::hypot(3.5, 3.5) - 0.2) / 0.33).margin(0.6));
  CHECK(p->stats().control_cycles >= 1);
  CHECK(report(*p, "ompl_brakes") == 0);
}

TEST_CASE("ompl planner: around a standing obstacle on the line to the goal", "[planner][ompl]") {
  const PlannerSetup s = paper_setup();
  auto p = make_planner(s);
  const auto world = [](double t) { return std::vector<ObstacleObservation>{obstacle(0, at(t, 1.75, 1.75, 0.0), 0.3)}; };
  const Drive d = drive(*p, s, world, 60.0);
  CHECK(d.goal);
  CHECK(d.bad_commands == 0);
  CHECK(report(*p, "ompl_brakes") == 0);
}

TEST_CASE("ompl planner: a prediction that crosses the followed path makes it replan around it", "[planner][ompl]") {
  const PlannerSetup s = paper_setup();
  auto p = make_planner(s);
  const BodyState robot = at(0.0, 0.0, 0.0, 0.785398);
  REQUIRE(p->sense(0.0, {}) == Status::ok);
  REQUIRE(p->start(0.0, robot) == Status::ok);
  REQUIRE(p->plan(0.0, robot) == Status::ok);
  REQUIRE(p->next_control_time() == 0.0);
  REQUIRE(p->control(0.0, robot) == Status::ok);
  Snapshot before;
  p->snapshot(before);
  REQUIRE(before.executing.points.size() > 10);

  // Far from the path, going away: nothing to do.
  CHECK(p->sense(0.1, {obstacle(0, at(0.1, 3.3, 0.3, -0.785398, 0.3))}) == Status::ok);
  CHECK(report(*p, "ompl_collision_replans") == 0);
  // Crossing the diagonal at (2, 2) from the right in about 2.5 s, when the robot (straight at
  // 0.33 m/s) is at about 0.8 m of the 2.8 m to it: predicted to collide, but not within brake_time.
  const double t = 0.2;
  const BodyState crossing = at(t, 2.0 + 0.3 * 2.5, 2.0, kPi, 0.3);
  CHECK(p->sense(t, {obstacle(0, crossing)}) == Status::ok);
  CHECK(report(*p, "ompl_collision_replans") == 1);
  CHECK(report(*p, "ompl_brakes") == 0);
  const double searches = report(*p, "ompl_searches");
  REQUIRE(p->plan(t, robot) == Status::ok);
  CHECK(report(*p, "ompl_searches") > searches);
  REQUIRE(p->next_control_time() == t);
  REQUIRE(p->control(t, robot) == Status::ok);
  CHECK(p->stats().trajectory_switches == 1);
  // The new path is clear of the crossing obstacle's prediction: sensing again asks nothing.
  CHECK(p->sense(t + 0.05, {obstacle(0, at(t + 0.05, crossing.pose.x - 0.015, 2.0, kPi, 0.3))}) == Status::ok);
  CHECK(report(*p, "ompl_collision_replans") == 1);
  Snapshot after;
  p->snapshot(after);
  CHECK(after.executing.points != before.executing.points);
}

TEST_CASE("ompl planner: brakes when the followed path collides within brake_time", "[planner][ompl]") {
  const PlannerSetup s = paper_setup();
  auto p = make_planner(s);
  const BodyState robot = at(1.0, 1.0, 1.0, 0.785398, 0.33);
  REQUIRE(p->sense(1.0, {}) == Status::ok);
  REQUIRE(p->start(1.0, robot) == Status::ok);
  REQUIRE(p->plan(1.0, robot) == Status::ok);
  REQUIRE(p->control(1.0, robot) == Status::ok);
  CHECK(p->command(1.0, robot).v > 0.3);
  // Coming head-on down the diagonal 0.9 m ahead: contact in about 0.5 s.
  CHECK(p->sense(1.0, {obstacle(0, at(1.0, 1.65, 1.65, -2.356194, 0.33))}) == Status::paused);
  CHECK(p->paused());
  CHECK(report(*p, "ompl_brakes") == 1);
  const Twist c = p->command(1.0, robot);
  CHECK(c.v == 0.0);
  CHECK(c.w == 0.0);
}

TEST_CASE("ompl planner: the same seed gives the same commands, twice in one process", "[planner][ompl]") {
  const auto commands = [](std::uint64_t seed) {
    const PlannerSetup s = paper_setup(seed);
    auto p = make_planner(s);
    Base base;
    base.s = at(0.0, 0.0, 0.0, 0.785398);
    const auto world = [](double t) { return std::vector<ObstacleObservation>{obstacle(0, at(t, 1.75, 1.75, 0.0), 0.3)}; };
    p->sense(0.0, world(0.0));
    p->start(0.0, base.s);
    std::ostringstream o;
    o.precision(17);
    for (int k = 0; k < 800; ++k) {
      const double t = k * 0.01;
      if (k % 7 == 0) p->sense(t, world(t));
      if (k % 5 == 0) p->plan(t, base.s);
      if (t >= p->next_control_time() - 1e-9) p->control(t, base.s);
      const Twist c = p->command(t, base.s);
      o << c.v << ' ' << c.w << '\n';
      base.step(c, s.robot.limits, 0.01);
    }
    return o.str();
  };
  const std::string a = commands(3);
  CHECK(commands(3) == a);
  CHECK(commands(4) != a);
}

TEST_CASE("ompl planner: non-finite input is refused", "[planner][ompl]") {
  auto p = make_planner(paper_setup());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(p->start(0.0, at(0.0, nan, 0.0, 0.0)) == Status::invalid_input);
  CHECK(p->start(0.0, at(0.0, 0.0, 0.0, 0.0)) == Status::ok);
  CHECK(p->sense(0.1, {obstacle(0, at(0.1, 1.0, nan, 0.0))}) == Status::invalid_input);
  CHECK(p->plan(nan, at(0.0, 0.0, 0.0, 0.0)) == Status::invalid_input);
  const Twist c = p->command(0.2, at(0.2, 0.0, nan, 0.0));
  CHECK(c.v == 0.0);
  CHECK(c.w == 0.0);
}

#endif  // RAMP_HAVE_OMPL
