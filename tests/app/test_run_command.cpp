// `ramp run` and `ramp validate` through the binary, as users and scripts call them.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "../run_binary.hpp"

using namespace ramp::test;
namespace fs = std::filesystem;

namespace {
nlohmann::json summary(const std::string& dir) { return nlohmann::json::parse(read_text(fs::path(dir) / "summary.json")); }
}  // namespace

TEST_CASE("ramp run with no scenario runs the default and writes every summary field", "[cli]") {
  TempDir d;
  const Result r = run_ramp("run --mode direct --out " + (d / "run"));
  INFO(r.err);
  REQUIRE((r.code == 0 || r.code == 3));
  CHECK(r.out.find("paper-three-dynamic direct seed 1") != std::string::npos);
  const auto s = summary(d / "run");
  for (const char* k : {"scenario", "seed", "mode", "outcome", "time_to_goal", "path_length", "collisions",
                        "min_clearance", "planning_cycles", "control_cycles", "sensing_cycles", "trajectory_switches",
                        "rotations_in_place", "imminent_collision_time", "planning_cycle_ms", "control_cycle_s",
                        "max_speed", "max_angular_speed", "max_accel", "max_angular_accel", "trace_hash", "wall_time",
                        "realtime_factor"})
    CHECK(s.contains(k));
  for (const char* k : {"mean", "sd", "p50", "p99", "max"}) CHECK(s["planning_cycle_ms"].contains(k));
  for (const char* k : {"mean", "sd"}) CHECK(s["control_cycle_s"].contains(k));
  CHECK(s["scenario"] == "paper-three-dynamic");
  CHECK(s["trace_hash"].get<std::string>().size() == 16);
  CHECK(s["sensing_cycles"].get<int>() > 0);
  // 15 Hz sensing over the run: one at t = 0 and one per 1/15 s after
  CHECK(s["sensing_cycles"].get<double>() == Approx(1 + 15 * s["sim_time"].get<double>()).margin(1.0));
}

TEST_CASE("direct mode reaches the goal of an empty world and exits 0", "[cli]") {
  TempDir d;
  const Result r = run_ramp("run scenarios/empty.yaml --mode direct --quiet --out " + (d / "run"));
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(r.out.empty());  // --quiet
  const auto s = summary(d / "run");
  CHECK(s["outcome"] == "goal");
  CHECK(s["collisions"] == 0);
  // the diagonal of the 3.5 m square less the goal tolerance, driven straight
  CHECK(s["path_length"].get<double>() == Approx(3.5 * std::sqrt(2.0) - 0.2).margin(0.01));
  CHECK(s["max_speed"].get<double>() <= 0.33 + 1e-6);
}

TEST_CASE("direct mode collides on a blocked line and exits 3 with outputs written", "[cli]") {
  TempDir d;
  const Result r = run_ramp("run scenarios/blocked.yaml --mode direct --out " + (d / "run"));
  CHECK(r.code == 3);
  const auto s = summary(d / "run");
  CHECK(s["outcome"] == "collision");
  CHECK(s["collisions"].get<int>() >= 1);
  CHECK(s["first_collision_with"] == "wall");
  CHECK(s["time_to_goal"].is_null());
  CHECK(s["min_clearance"].get<double>() < 0.005);
}

TEST_CASE("bad input exits 2 and writes nothing", "[cli]") {
  TempDir d;
  std::ofstream(d / "bad.yaml") << "name: bad\nworld: {size: [3, 3]}\nrobot:\n  start: [0, 0, 0]\n  goal: [1, 1]\n  speed: 3\n";
  SECTION("an unknown key, reported at its line and column") {
    const Result r = run_ramp("run " + (d / "bad.yaml") + " --out " + (d / "out"));
    CHECK(r.code == 2);
    CHECK(r.err.find("bad.yaml:6:3:") != std::string::npos);
    CHECK(r.err.find("speed") != std::string::npos);
  }
  SECTION("a --set path that does not exist") {
    const Result r = run_ramp("run scenarios/empty.yaml --set planner.no_such_key=1 --out " + (d / "out"));
    CHECK(r.code == 2);
    CHECK(r.err.find("no_such_key") != std::string::npos);
  }
  SECTION("a missing file") {
    const Result r = run_ramp("run " + (d / "missing.yaml") + " --out " + (d / "out"));
    CHECK(r.code == 2);
  }
  SECTION("an unknown option") {
    const Result r = run_ramp("run scenarios/empty.yaml --frobnicate --out " + (d / "out"));
    CHECK(r.code == 2);
  }
  SECTION("a video name that is not .mp4") {
    const Result r = run_ramp("run scenarios/empty.yaml --video " + (d / "v.avi") + " --out " + (d / "out"));
    CHECK(r.code == 2);
    CHECK_FALSE(fs::exists(d / "v.avi"));
  }
  CHECK_FALSE(fs::exists(d / "out"));
}

TEST_CASE("the trace CSV has one row per body per physics step with the contract's columns", "[cli]") {
  TempDir d;
  const Result r = run_ramp("run scenarios/paper-one-dynamic.yaml --mode direct --set duration=3 --trace " +
                            (d / "t.csv") + " --out " + (d / "run"));
  REQUIRE((r.code == 0 || r.code == 3));
  const std::string csv = read_text(d / "t.csv");
  CHECK(csv.rfind("t,body,x,y,theta,v,w,lateral\n", 0) == 0);
  const auto s = summary(d / "run");
  const long steps = s["physics_steps"].get<long>();
  const long rows = static_cast<long>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  CHECK(rows == 2 * (steps + 1));  // robot and one obstacle, t = 0 included
}

TEST_CASE("ramp validate prints FILE:LINE:COLUMN per problem and exits 2", "[cli]") {
  TempDir d;
  std::ofstream(d / "two.yaml") << "name: Two\nworld: {size: [3, -3]}\nrobot: {start: [0, 0, 0], goal: [1, 1]}\n";
  const Result bad = run_ramp("validate " + (d / "two.yaml"));
  CHECK(bad.code == 2);
  CHECK(bad.err.find("two.yaml:1:7:") != std::string::npos);   // name
  CHECK(bad.err.find("two.yaml:2:") != std::string::npos);     // size
  const Result good = run_ramp("validate scenarios/paper-three-dynamic.yaml scenarios/empty.yaml");
  CHECK(good.code == 0);
}

TEST_CASE("an override before the scenario takes one value, the scenario stays the scenario", "[cli]") {
  TempDir d;
  const Result r = run_ramp("run --set duration=2 scenarios/empty.yaml --mode direct --quiet --out " + (d / "run"));
  CHECK(r.code == 3);  // 2 s is too short to reach the goal
  const auto s = summary(d / "run");
  CHECK(s["scenario"] == "empty");
  CHECK(s["sim_time"].get<double>() == Approx(2.0));
  const Result v = run_ramp("validate --set seed=2 scenarios/empty.yaml");
  CHECK(v.code == 0);
}
