// The wall-clock executive on bases in this process: a SimBase to the goal; stale odometry,
// planner faults, exceptions and stop requests send zero velocity. Nothing here asserts how long
// anything took (a loaded machine may be slow): the assertions are about what was sent in what
// order and why; how fast the bridge reacts is measured over ROS and reported, not asserted.

#include <atomic>
#include <thread>

#include <catch2/catch.hpp>

#include "bridge/sim_base.hpp"
#include "bridge/wall_clock_executive.hpp"
#include "fake_base.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;
using namespace ramp::bridge;
using ramp::test::FakeBase;
using ramp::test::zero;

namespace {

/// 1 m to the goal; one obstacle drives along the far side.
const char* const kScenario = R"(name: bridge-unit
description: a short drive past one moving obstacle
duration: 30
world: {size: [2.0, 1.6]}
robot: {start: [0.3, 0.5, 0.0], goal: [1.3, 0.5]}
obstacles:
  - name: passer
    start: [1.7, 1.3, 3.141593]
    script:
      - straight: {speed: 0.2, time: 6}
)";

sim::Scenario scenario(std::vector<std::string> sets = {}) {
  const auto r = sim::load_scenario_text(kScenario, "unit.yaml", sets);
  REQUIRE(r.errors.empty());
  return *r.scenario;
}

/// The scenario without its obstacle: a FakeBase reports none.
sim::Scenario alone(std::vector<std::string> sets = {}) {
  sets.push_back("obstacles=[]");
  return scenario(sets);
}

/// Publishes the robot standing at `pose` every 20 ms while `on`; NaN poses while `nan`.
struct Publisher {
  FakeBase& base;
  Pose pose;
  std::atomic<bool> on{true}, nan{false}, done{false};
  std::thread thread;
  Publisher(FakeBase& b, const Pose& p) : base(b), pose(p) {
    thread = std::thread([this] {
      while (!done.load()) {
        if (on.load()) base.odometry(nan.load() ? Pose{std::nan(""), 0.0, 0.0} : pose);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });
  }
  ~Publisher() {
    done.store(true);
    thread.join();
  }
};

/// run_wall_clock in a thread of its own, joined by the destructor (after a stop request).
struct Running {
  StopFlag stop;
  BridgeReport report;
  std::vector<std::string> said;
  std::mutex m;
  std::thread thread;
  Running(Base& base, const sim::Scenario& sc, const WallClockParams& p) {
    thread = std::thread([&, p] {
      report = run_wall_clock(base, sc, p, stop, [this](const std::string& s) {
        std::lock_guard<std::mutex> l(m);
        said.push_back(s);
      });
    });
  }
  ~Running() { join(); }
  void join() {
    stop.request("test");
    if (thread.joinable()) thread.join();
  }
  bool said_part(const std::string& part) {
    std::lock_guard<std::mutex> l(m);
    for (const auto& s : said)
      if (s.find(part) != std::string::npos) return true;
    return false;
  }
};

template <class Pred>
bool eventually(Pred pred, double timeout) {
  const double until = steady_seconds() + timeout;
  while (!pred() && steady_seconds() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return pred();
}

bool moving(const FakeBase& b) {
  const auto s = b.sent();
  return !s.empty() && !zero(s.back().cmd);
}

}  // namespace

TEST_CASE("wall-clock executive: a SimBase is driven to the goal", "[bridge][executive]") {
  const sim::Scenario sc = scenario();
  SimBase sim(sc, SimBaseParams::from(sc));
  StopFlag sim_stop;
  sim::RunSummary summary;
  std::thread world([&] { summary = sim.run(sim_stop); });
  StopFlag stop;
  std::vector<std::string> said;
  const BridgeReport r = run_wall_clock(sim, sc, WallClockParams::from(sc), stop, [&](const std::string& s) {
    said.push_back(s);
  });
  sim_stop.request("test done");
  world.join();
  INFO(to_string(r.outcome) << ": " << r.reason);
  CHECK(r.outcome == BridgeOutcome::goal);
  REQUIRE(r.time_to_goal);
  CHECK(summary.outcome == "goal");
  CHECK(summary.collisions == 0);
  CHECK(r.missing.empty());
  CHECK(r.planning_cycles > 0);
  CHECK(r.sensing_cycles > 0);
  CHECK(r.control_cycles > 0);
  CHECK(r.stale_stops == 0);
  CHECK(r.command_latency_ms.n > 0);
  const auto cmds = sim.commands();
  REQUIRE_FALSE(cmds.empty());
  CHECK(zero(cmds.back().second));  // the goal stops the base
}

TEST_CASE("wall-clock executive: stale odometry stops the base at once, fresh odometry resumes",
          "[bridge][executive][safety]") {
  const sim::Scenario sc = alone();
  FakeBase base;
  Publisher pub(base, sc.robot.start);
  WallClockParams p = WallClockParams::from(sc);
  Running run(base, sc, p);
  REQUIRE(eventually([&] { return moving(base); }, 10.0));

  pub.on.store(false);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // any message in flight has landed
  const double last = base.robot().state.t;
  // Until the executive has sent a zero command after the last odometry (however long the
  // machine takes to get there), then a little longer: zeros must keep coming.
  REQUIRE(eventually(
      [&] {
        for (const auto& s : base.sent())
          if (s.t > last && zero(s.cmd)) return true;
        return false;
      },
      30.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const double resumed = steady_seconds();
  pub.on.store(true);
  REQUIRE(eventually([&] { return moving(base); }, 10.0));
  run.join();

  const auto sent = base.sent();
  double first_zero = -1.0;
  bool only_zero = true;
  for (const auto& s : sent) {
    if (s.t <= last || s.t >= resumed) continue;
    if (first_zero < 0.0 && zero(s.cmd)) first_zero = s.t;
    if (first_zero >= 0.0) only_zero = only_zero && zero(s.cmd);
  }
  REQUIRE(first_zero > 0.0);
  INFO("zero " << first_zero - last << " s after the last odometry");
  CHECK(only_zero);  // zeros keep coming while it is stale
  CHECK(run.report.stale_stops == 1);
  CHECK(run.report.stale_time > 0.0);
  // it stopped because the odometry was older than stale_timeout, not before
  CHECK(first_zero - last > p.stale_timeout);
  CHECK(run.said_part("robot odometry is"));
  CHECK(run.said_part("fresh again"));
  CHECK(run.report.outcome == BridgeOutcome::interrupted);
  CHECK(zero(base.sent().back().cmd));
}

TEST_CASE("wall-clock executive: a planner fault (invalid input) sends zero at once and ends the run",
          "[bridge][executive][safety]") {
  const sim::Scenario sc = alone();
  FakeBase base;
  Publisher pub(base, sc.robot.start);
  Running run(base, sc, WallClockParams::from(sc));
  REQUIRE(eventually([&] { return moving(base); }, 10.0));
  const double t_nan = steady_seconds();
  pub.nan.store(true);
  REQUIRE(eventually([&] { return run.said_part("planner fault"); }, 5.0));
  run.thread.join();
  CHECK(run.report.outcome == BridgeOutcome::fault);
  CHECK(run.report.reason.find("invalid input") != std::string::npos);
  // From the first zero after the bad odometry on, only zeros (a command computed before it
  // may still go out first).
  bool zero_seen = false, nonzero_after = false;
  for (const auto& s : base.sent()) {
    if (s.t < t_nan) continue;
    if (zero(s.cmd)) zero_seen = true;
    else if (zero_seen) nonzero_after = true;
  }
  CHECK(zero_seen);
  CHECK_FALSE(nonzero_after);
  CHECK(zero(base.sent().back().cmd));
}

TEST_CASE("wall-clock executive: an exception in a cycle is a fault: zero velocity", "[bridge][executive][safety]") {
  const sim::Scenario sc = alone();
  FakeBase base;
  Publisher pub(base, sc.robot.start);
  base.throw_from_call(10);  // the tenth sensing cycle
  Running run(base, sc, WallClockParams::from(sc));
  REQUIRE(eventually([&] { return run.said_part("planner fault"); }, 10.0));
  run.thread.join();
  CHECK(run.report.outcome == BridgeOutcome::fault);
  CHECK(run.report.reason.find("the base failed") != std::string::npos);
  REQUIRE_FALSE(base.sent().empty());
  CHECK(zero(base.sent().back().cmd));
}

TEST_CASE("wall-clock executive: a stop request sends zero velocity and ends as interrupted",
          "[bridge][executive][safety]") {
  const sim::Scenario sc = alone();
  FakeBase base;
  Publisher pub(base, sc.robot.start);
  Running run(base, sc, WallClockParams::from(sc));
  REQUIRE(eventually([&] { return moving(base); }, 10.0));
  run.join();
  CHECK(run.report.outcome == BridgeOutcome::interrupted);
  CHECK(zero(base.sent().back().cmd));
  CHECK(run.said_part("stopped (test)"));
}

TEST_CASE("wall-clock executive: no robot odometry within startup_timeout", "[bridge][executive]") {
  const sim::Scenario sc = alone({"bridge.startup_timeout=0.3"});
  FakeBase base;
  StopFlag stop;
  std::vector<std::string> said;
  const BridgeReport r =
      run_wall_clock(base, sc, WallClockParams::from(sc), stop, [&](const std::string& s) { said.push_back(s); });
  CHECK(r.outcome == BridgeOutcome::no_odometry);
  REQUIRE_FALSE(base.sent().empty());
  CHECK(zero(base.sent().back().cmd));
  REQUIRE_FALSE(said.empty());
  CHECK(said.back().find("no robot odometry within 0.3 s") != std::string::npos);
}

TEST_CASE("SimBase holds the world at t = 0 until the first command, and stops a robot whose commands stop",
          "[bridge][sim_base]") {
  const sim::Scenario sc = scenario();
  SimBase sim(sc, SimBaseParams::from(sc));
  StopFlag stop;
  sim::RunSummary summary;
  std::thread world([&] { summary = sim.run(stop); });
  REQUIRE(eventually([&] { return sim.robot().seq >= 5; }, 5.0));  // publishing while it waits
  CHECK_FALSE(sim.started());
  CHECK(sim.robot().state.pose.x == sc.robot.start.x);
  std::vector<ObstacleSample> obs;
  sim.obstacles(obs);
  REQUIRE(obs.size() == 1);
  CHECK(obs[0].index == 0);
  CHECK(obs[0].state.pose.x == Approx(sc.obstacles[0].start.x).margin(1e-6));  // Box2D keeps floats

  const double t0 = sim.robot().state.t;
  sim.send(Twist{0.3, 0.0});  // once, then nothing: the command times out after 0.6 s
  // Until the world has run 1.5 s by its own odometry stamps, however long that takes.
  REQUIRE(eventually([&] { return sim.robot().state.t - t0 >= 1.5; }, 60.0));
  stop.request("test");
  world.join();
  CHECK(sim.started());
  CHECK(summary.outcome == "timeout");
  CHECK(summary.sim_time > 1.0);
  INFO("path " << summary.path_length << " m");
  CHECK(summary.path_length > 0.05);
  CHECK(summary.path_length < 0.3);  // 0.45 m had it kept going
  CHECK(sim.robot().state.v == Approx(0.0).margin(1e-6));
}

TEST_CASE("SimBase publishes the obstacles under the scenario's hostile conditions", "[bridge][sim_base][hostile]") {
  // Latency: each obstacle state published is 0.5 s old and stamped so.
  {
    const sim::Scenario sc = scenario({"hostile.latency=0.5"});
    SimBase sim(sc, SimBaseParams::from(sc));
    StopFlag stop;
    std::thread world([&] { sim.run(stop); });
    sim.send(Twist{});
    std::vector<ObstacleSample> obs;
    REQUIRE(eventually(
        [&] {
          sim.obstacles(obs);
          return !obs.empty() && obs[0].received - obs[0].state.t > 0.49;
        },
        10.0));
    CHECK(obs[0].received - obs[0].state.t == Approx(0.5).margin(0.011));
    stop.request("test");
    world.join();
  }
  // Every publication after t = 0 lost: the obstacle seems to stand at its start while it drives.
  {
    const sim::Scenario sc = scenario({"hostile.dropout=1"});
    SimBase sim(sc, SimBaseParams::from(sc));
    StopFlag stop;
    sim::RunSummary summary;
    std::thread world([&] { summary = sim.run(stop); });
    sim.send(Twist{});
    // Until the world has run 0.6 s by its own odometry stamps (no wall-clock assumption).
    REQUIRE(eventually([&] { return sim.robot().seq > 0; }, 10.0));
    const double t0 = sim.robot().state.t;
    REQUIRE(eventually([&] { return sim.robot().state.t - t0 > 0.6; }, 10.0));
    stop.request("test");
    world.join();
    CHECK(summary.sim_time > 0.5);
    std::vector<ObstacleSample> obs;
    sim.obstacles(obs);
    REQUIRE(obs.size() == 1);
    CHECK(obs[0].state.pose.x == Approx(sc.obstacles[0].start.x).margin(1e-6));
  }
}
