// Hostile conditions (scenario key `hostile:`) do what they say in the plant, leave everything
// else alone, and every mode keeps working through each of them.

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "run_checks.hpp"
#include "sim/executive.hpp"
#include "sim/obstacle_disruption.hpp"
#include "sim/plant.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

namespace {

Scenario load(const std::string& file, const std::vector<std::string>& sets = {}) {
  auto r = load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/" + file, sets);
  for (const auto& e : r.errors) FAIL(e.str());
  return *r.scenario;
}

Scenario text(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  auto r = load_scenario_text(yaml, "t.yaml", sets);
  for (const auto& e : r.errors) FAIL(e.str());
  return *r.scenario;
}

/// A large world: the robot parked in a corner, a mover driving straight at 0.3 m/s for 60 s
/// (index 0) and a static box (index 1).
const std::string kMover =
    "name: mover\n"
    "duration: 60\n"
    "world: {size: [40, 40]}\n"
    "robot: {start: [0.5, 0.5, 0], goal: [0.5, 0.5]}\n"
    "obstacles:\n"
    "  - {name: m, start: [2, 20, 0], script: [{straight: {speed: 0.3, time: 60}}]}\n"
    "  - {name: box, shape: {box: [0.4, 0.4]}, start: [20, 2, 0], static: true}\n"
    "sim: {stop_on_collision: false}\n";

/// Step the plant for `seconds` with the robot driven by `cmd`; `each` after every step.
template <class F>
void drive(Plant& p, double seconds, const Twist& cmd, F&& each) {
  const long steps = std::lround(seconds / p.dt());
  for (long k = 0; k < steps; ++k) {
    p.step(cmd);
    each();
  }
}

}  // namespace

TEST_CASE("hostile: a file with every condition at its default runs bit for bit as one without them", "[hostile]") {
  const auto plain = run_scenario(load("paper-three-dynamic.yaml", {"duration=20"}));
  const auto zero = run_scenario(load("paper-three-dynamic.yaml",
                                      {"duration=20", "hostile.dropout=0", "hostile.latency=0", "hostile.noise.speed=0",
                                       "hostile.halts.time=3", "hostile.odometry_jump.dx=0.5"}));  // `at` is forever
  CHECK(plain.summary.trace_hash == zero.summary.trace_hash);
  CHECK(plain.summary.sensing_cycles == zero.summary.sensing_cycles);
}

TEST_CASE("hostile.dropout: lost sensing cycles are not given to the planner, the first never is", "[hostile]") {
  const Scenario dropped = text(kMover, {"hostile.dropout=1"});
  Plant all(dropped);
  std::vector<planner::ObstacleObservation> out;
  CHECK(all.sense(out));  // t = 0
  CHECK(out.size() == 2);
  int lost = 0;
  drive(all, 2.0, Twist{}, [&] { lost += all.sense(out) ? 0 : 1; });
  CHECK(lost == 200);

  // Through the executive: with p = 1 the planner senses only at t = 0; with p = 0.5 about half.
  const Scenario one = load("paper-three-dynamic.yaml", {"duration=10", "hostile.dropout=1"});
  const auto r1 = run_scenario(one);
  CHECK(r1.summary.sensing_cycles == 1);
  const auto r0 = run_scenario(load("paper-three-dynamic.yaml", {"duration=10"}));
  const auto rh = run_scenario(load("paper-three-dynamic.yaml", {"duration=10", "hostile.dropout=0.5"}));
  INFO("sensing cycles: all " << r0.summary.sensing_cycles << ", half lost " << rh.summary.sensing_cycles);
  const double kept = double(rh.summary.sensing_cycles) / double(r0.summary.sensing_cycles);
  if (rh.summary.sim_time == r0.summary.sim_time) {
    CHECK(kept > 0.3);
    CHECK(kept < 0.7);
  }
  // --realtime runs the same plant: p = 1 there too leaves the planner with the cycle at t = 0.
  RunOptions realtime;
  realtime.realtime = true;
  CHECK(run_scenario(load("paper-three-dynamic.yaml", {"duration=1", "hostile.dropout=1"}), realtime)
            .summary.sensing_cycles == 1);
  // The same seed loses the same cycles.
  CHECK(run_scenario(load("paper-three-dynamic.yaml", {"duration=10", "hostile.dropout=0.5"})).summary.trace_hash ==
        rh.summary.trace_hash);
}

TEST_CASE("hostile.latency: the planner receives the states of `latency` ago, stamped then", "[hostile]") {
  const double latency = 0.3;  // 30 steps
  const Scenario late = text(kMover, {"hostile.latency=0.3"});
  Plant p(late);
  std::map<long, std::vector<planner::ObstacleObservation>> truth;  // by step
  std::vector<planner::ObstacleObservation> now, got;
  p.observe(now);
  truth[0] = now;
  REQUIRE(p.sense(got));
  CHECK(got[0].state.pose.x == truth[0][0].state.pose.x);
  long k = 0;
  drive(p, 5.0, Twist{}, [&] {
    ++k;
    p.observe(now);
    truth[k] = now;
    REQUIRE(p.sense(got));
    const long then = std::max(0L, k - 30);
    INFO("t = " << p.time());
    CHECK(got[0].state.t == Approx(truth[then][0].state.t));
    CHECK(got[0].state.pose.x == truth[then][0].state.pose.x);
    CHECK(got[0].state.v == truth[then][0].state.v);
    CHECK(got[0].footprint.radius == truth[k][0].footprint.radius);
  });
  CHECK(got[0].state.t == Approx(p.time() - latency));
  CHECK(got[0].state.pose.x < now[0].state.pose.x - 0.3 * latency * 0.99);  // the mover is 9 cm further on
}

TEST_CASE("hostile.noise: received states are noisy with the given spread, ground truth is not", "[hostile]") {
  const Scenario sc = text(kMover, {"hostile.noise.position=0.05", "hostile.noise.heading=0.1",
                                    "hostile.noise.speed=0.02", "hostile.noise.turn_rate=0.2"});
  const Scenario plain = text(kMover);
  Plant p(sc), q(plain);
  std::vector<planner::ObstacleObservation> truth, got;
  double sx = 0, sxx = 0, sv = 0, svv = 0, sth = 0, sw = 0;
  int n = 0;
  drive(p, 20.0, Twist{}, [&] {
    p.observe(truth);
    REQUIRE(p.sense(got));
    const double ex = got[0].state.pose.x - truth[0].state.pose.x, ev = got[0].state.v - truth[0].state.v;
    sx += ex;
    sxx += ex * ex;
    sv += ev;
    svv += ev * ev;
    sth += std::pow(wrap_angle(got[0].state.pose.theta - truth[0].state.pose.theta), 2);
    sw += std::pow(got[0].state.w - truth[0].state.w, 2);
    ++n;
    CHECK(got[1].state.pose.x == truth[1].state.pose.x);  // the static box is known from the map
    CHECK(got[1].state.pose.theta == truth[1].state.pose.theta);
  });
  CHECK(std::abs(sx / n) < 0.005);
  CHECK(std::sqrt(sxx / n) == Approx(0.05).epsilon(0.1));
  CHECK(std::abs(sv / n) < 0.002);
  CHECK(std::sqrt(svv / n) == Approx(0.02).epsilon(0.1));
  CHECK(std::sqrt(sth / n) == Approx(0.1).epsilon(0.1));
  CHECK(std::sqrt(sw / n) == Approx(0.2).epsilon(0.1));
  // Ground truth: a planner that ignores obstacles drives the same run, with the same hash.
  const std::vector<std::string> direct{"planner.mode=direct", "duration=20"};
  std::vector<std::string> noisy = direct;
  noisy.insert(noisy.end(), {"hostile.noise.position=0.05", "hostile.noise.heading=0.1", "hostile.latency=0.5",
                             "hostile.dropout=0.5"});
  CHECK(run_scenario(load("paper-three-dynamic.yaml", noisy)).summary.trace_hash ==
        run_scenario(load("paper-three-dynamic.yaml", direct)).summary.trace_hash);
}

TEST_CASE("hostile.halts and reversals: visible in the obstacle's ground-truth track", "[hostile]") {
  const auto track = [](const Scenario& sc, std::vector<ObstacleDisruption::State>& states) {
    Plant p(sc);
    std::vector<BodyKinematics> out;
    drive(p, 60.0, Twist{}, [&] {
      out.push_back(p.kinematics(1));
      states.push_back(p.disruption(0));
    });
    return out;
  };
  using S = ObstacleDisruption::State;
  std::vector<S> off_states, halt_states, rev_states, both_states;
  const auto off = track(text(kMover), off_states);
  const auto halts = track(text(kMover, {"hostile.halts.rate=0.1", "hostile.halts.time=2"}), halt_states);
  const auto revs = track(text(kMover, {"hostile.reversals.rate=0.1", "hostile.reversals.time=2"}), rev_states);
  const auto both = track(text(kMover, {"hostile.halts.rate=0.1", "hostile.halts.time=2", "hostile.reversals.rate=0.1",
                                        "hostile.reversals.time=2"}),
                          both_states);
  for (std::size_t k = 50; k < off.size() - 1; ++k) CHECK(off[k].v == Approx(0.3));  // after the start
  // Halts: the mover stands within a drive's deceleration (0.3 s) of each halt's start.
  int halted = 0, standing = 0, reversing = 0, backwards = 0;
  for (std::size_t k = 40; k < halts.size(); ++k) {
    const bool settled = [&] {
      for (std::size_t j = k - 40; j <= k; ++j)
        if (halt_states[j] != S::halted) return false;
      return true;
    }();
    if (!settled) continue;
    ++halted;
    if (std::abs(halts[k].v) < 1e-6) ++standing;
  }
  for (std::size_t k = 70; k < revs.size(); ++k) {  // from 0.3 to -0.3 m/s at 1 m/s^2: 0.6 s
    bool settled = true;
    for (std::size_t j = k - 70; j <= k; ++j) settled = settled && rev_states[j] == S::reversing;
    if (!settled) continue;
    ++reversing;
    if (revs[k].v == Approx(-0.3)) ++backwards;
  }
  INFO("steps halted " << halted << ", reversing " << reversing);
  CHECK(halted > 100);  // rate 0.1/s over ~60 s: a few halts of 2 s
  CHECK(standing == halted);
  CHECK(reversing > 50);
  CHECK(backwards == reversing);
  // Independent streams: halts happen at the same times with reversals on; the halt wins.
  for (std::size_t k = 0; k < halt_states.size(); ++k) {
    CHECK((halt_states[k] == S::halted) == (both_states[k] == S::halted));
    if (both_states[k] == S::reversing) CHECK(rev_states[k] == S::reversing);
  }
  // A static obstacle is never disrupted, and the same seed gives the same events.
  std::vector<S> again;
  track(text(kMover, {"hostile.halts.rate=0.1", "hostile.halts.time=2"}), again);
  CHECK(again == halt_states);
  ObstacleDisruption fixed(text(kMover, {"hostile.halts.rate=10"}).hostile, 1, 1, true);
  for (double t = 0; t < 10; t += 0.1) CHECK(fixed.state(t) == S::none);
}

TEST_CASE("hostile.odometry_jump: the odometry jumps at `at` and stays off, the robot does not", "[hostile]") {
  const Scenario sc = text(kMover, {"hostile.odometry_jump.at=2", "hostile.odometry_jump.dx=0.3",
                                    "hostile.odometry_jump.dy=-0.2", "hostile.odometry_jump.dtheta=0.1"});
  const Scenario plain = text(kMover);
  Plant p(sc), q(plain);
  const Twist cmd{0.2, 0.1};
  bool seen = false;
  drive(p, 6.0, cmd, [&] {
    q.step(cmd);
    const Pose truth = p.kinematics(0).pose;
    CHECK(truth.x == q.kinematics(0).pose.x);  // the robot's motion is unchanged
    const Pose odo = p.odometry().pose;
    INFO("t = " << p.time());
    if (p.time() < 2.0 - 1e-9) {
      CHECK(odo.x == truth.x);
      CHECK(odo.theta == truth.theta);
      return;
    }
    if (!seen) {  // the first step ending at or after 2 s
      seen = true;
      CHECK(p.time() == Approx(2.0));
      CHECK(odo.x == Approx(truth.x + 0.3));
      CHECK(odo.y == Approx(truth.y - 0.2));
      CHECK(wrap_angle(odo.theta - truth.theta) == Approx(0.1));
    }
    CHECK(wrap_angle(odo.theta - truth.theta) == Approx(0.1));
    CHECK(p.odometry().v == Approx(p.kinematics(0).v));
  });
  CHECK(seen);
  // Afterwards the odometry reports the motion turned by dtheta: it moved as far, at 0.1 rad more.
  const Pose end = p.odometry().pose;
  CHECK(std::hypot(end.x - (p.kinematics(0).pose.x + 0.3), end.y - (p.kinematics(0).pose.y - 0.2)) > 1e-3);
}

TEST_CASE("hostile: every mode keeps working through each condition", "[hostile][modes]") {
  const std::map<std::string, std::vector<std::string>> conditions{
      {"dropout", {"hostile.dropout=0.5"}},
      {"all lost", {"hostile.dropout=1"}},
      {"latency", {"hostile.latency=0.4"}},
      {"noise", {"hostile.noise.position=0.05", "hostile.noise.heading=0.1", "hostile.noise.speed=0.05",
                 "hostile.noise.turn_rate=0.1"}},
      {"halts", {"hostile.halts.rate=0.2", "hostile.halts.time=2"}},
      {"reversals", {"hostile.reversals.rate=0.2", "hostile.reversals.time=2"}},
      {"odometry jump", {"hostile.odometry_jump.at=5", "hostile.odometry_jump.dx=0.3", "hostile.odometry_jump.dy=-0.3",
                         "hostile.odometry_jump.dtheta=0.3"}},
  };
  for (const std::string& mode : available_modes()) {
    for (const auto& [name, sets] : conditions) {
      std::vector<std::string> all{"planner.mode=" + mode, "duration=30"};
      all.insert(all.end(), sets.begin(), sets.end());
      const Scenario sc = load("paper-three-dynamic.yaml", all);
      INFO("mode " << mode << ", " << name);
      check_run(sc, run_scenario(sc));
    }
    const Scenario sc = load("hostile-three-dynamic.yaml", {"planner.mode=" + mode, "duration=30"});
    INFO("mode " << mode << ", hostile-three-dynamic.yaml (every condition)");
    check_run(sc, run_scenario(sc));
  }
}
