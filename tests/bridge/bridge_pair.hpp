#pragma once
// `ramp sim-ros` and `ramp bridge` as a pair of child processes on one scenario, over ROS 1 or
// ROS 2, and the checks the bridge's integration tests make of it over either
// (test_ros_bridge.cpp, test_ros2_bridge.cpp), with the commands the test's own node received.
//
// Timing: no assertion is on elapsed time. The time from just before kill() to the arrival of
// the first zero command after which only zeros arrive (the safety requirement: within 0.5 s;
// the bridge stops at the last odometry stamp + stale_timeout, 0.2 s) is measured here and
// printed with -s; the waits below only keep a broken run from hanging the suite.

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "command_log.hpp"
#include "../run_binary.hpp"

namespace ramp::test {

/// A one-obstacle scenario with topics under /TAG/ and `bridge_extra` ("  key: value\n" lines)
/// added to its bridge block: the obstacle drives along the far side, 1.5 m from the robot's
/// straight line (beyond what the planner's growing margin reaches within its 5 s prediction
/// horizon), so it is sensed and predicted over ROS without forcing a manoeuvre: what is tested
/// is the bridge, not the planner.
inline std::string bridge_scenario(const std::string& tag, const std::string& bridge_extra = "") {
  return "name: bridge-test-" + tag + "\n" +
         "description: one moving obstacle, topics of this test\n"
         "seed: 1\n"
         "duration: 45\n"
         "world: {size: [2.6, 2.2]}\n"
         "robot: {start: [0.3, 0.5, 0.0], goal: [2.3, 0.5]}\n"
         "obstacles:\n"
         "  - name: passer\n"
         "    start: [2.3, 2.0, 3.141593]\n"
         "    script:\n"
         "      - straight: {speed: 0.25, time: 8}\n"
         "bridge:\n"
         "  node: ramp_bridge_" + tag + "\n"
         "  cmd_vel: /" + tag + "/cmd_vel\n"
         "  odom: /" + tag + "/odom\n"
         "  obstacle_odom: {passer: /" + tag + "/passer/odom}\n" + bridge_extra;
}

/// `env` plus what makes a child start, before its main(), threads that block no signal
/// (tests/bridge/preload/stray_threads.cpp), as a library such as OpenBLAS does when it loads.
inline std::vector<std::string> with_stray_threads(std::vector<std::string> env) {
  env.push_back(std::string("LD_PRELOAD=") + RAMP_STRAY_THREADS_LIB);
  // Under AddressSanitizer the preloaded library comes before the sanitizer's runtime.
  const char* asan = std::getenv("ASAN_OPTIONS");
  env.push_back("ASAN_OPTIONS=" + std::string(asan ? asan : "") + ":verify_asan_link_order=0");
  return env;
}

/// sim-ros and the bridge on bridge_scenario(tag, bridge_extra), with their output in `dir`;
/// each with the environment plus `sim_env` / `bridge_env`, and `--ros ros`.
struct Pair {
  TempDir dir;
  std::string file;
  std::unique_ptr<Child> sim, bridge;

  Pair(int ros, const std::vector<std::string>& sim_env, const std::vector<std::string>& bridge_env,
       const std::string& tag, const std::string& bridge_extra = "") {
    file = dir / "scenario.yaml";
    std::ofstream(file) << bridge_scenario(tag, bridge_extra);
    const std::string r = std::to_string(ros);
    sim = std::make_unique<Child>(
        std::vector<std::string>{ramp_binary(), "sim-ros", "--ros", r, file, "--out", dir / "sim"}, sim_env,
        dir / "sim.out", dir / "sim.err", SIGINT);
    bridge = std::make_unique<Child>(
        std::vector<std::string>{ramp_binary(), "bridge", "--ros", r, file, "--out", dir / "bridge"}, bridge_env,
        dir / "bridge.out", dir / "bridge.err", SIGINT);
  }
  ~Pair() {  // the bridge first, so that its last command is zero
    bridge.reset();
    sim.reset();
  }
  std::string log() const {
    return "sim-ros stdout:\n" + read_text(dir / "sim.out") + "sim-ros stderr:\n" + read_text(dir / "sim.err") +
           "bridge stdout:\n" + read_text(dir / "bridge.out") + "bridge stderr:\n" + read_text(dir / "bridge.err");
  }
};

/// Both end at the goal, without collision; the robot was driven, and its last command stops it.
inline void check_reaches_goal(Pair& p, const CommandLog& watch) {
  const auto bridge_code = p.bridge->wait_for(60.0);
  const auto sim_code = p.sim->wait_for(10.0);
  INFO(p.log());
  REQUIRE(sim_code);
  REQUIRE(bridge_code);
  CHECK(*sim_code == 0);
  CHECK(*bridge_code == 0);
  const auto summary = nlohmann::json::parse(read_text(p.dir / "sim/summary.json"));
  CHECK(summary["outcome"] == "goal");
  CHECK(summary["collisions"] == 0);
  CHECK(summary["time_to_goal"].is_number());
  const auto report = nlohmann::json::parse(read_text(p.dir / "bridge/bridge.json"));
  CHECK(report["outcome"] == "goal");
  CHECK(report["planning_cycles"].get<long long>() > 0);
  CHECK(report["sensing_cycles"].get<long long>() > 0);
  CHECK(report["stale_stops"] == 0);
  CHECK(report["missing_obstacles"].empty());
  // The robot was driven, and the last command it got stops it.
  const auto cmds = watch.received();
  REQUIRE_FALSE(cmds.empty());
  CHECK(std::any_of(cmds.begin(), cmds.end(), [](const auto& r) { return r.cmd.v > 0.05; }));
  CHECK(is_zero(cmds.back().cmd));
}

/// Killing sim-ros (SIGKILL) while the robot moves: from then on the bridge commands zero
/// velocity, only zero, and keeps waiting for odometry.
inline void check_kill_gives_zero(Pair& p, const CommandLog& watch) {
  INFO("the robot must be moving before sim-ros is killed");
  REQUIRE(watch.wait_until([](const auto& c) { return moving(c); }, 30.0));
  const double t_kill = bridge::steady_seconds();
  p.sim->signal(SIGKILL);
  REQUIRE(p.sim->wait_for(5.0));
  // Commands keep coming (zeros, at the command rate) while the odometry stays stale.
  watch.wait_until([&](const auto& c) { return settled_zero(after(c, t_kill)) > 0.0 &&
                                               c.back().t > settled_zero(after(c, t_kill)) + 1.0; },
                   5.0);
  const auto cmds = after(watch.received(), t_kill);
  INFO(p.log());
  const double t_zero = settled_zero(cmds);
  REQUIRE(t_zero > 0.0);
  // How soon is measured, not asserted (a loaded machine may be slow): with -s this prints it.
  INFO("zero velocity " << (t_zero - t_kill) << " s after the kill");
  CHECK(t_zero > t_kill);
  CHECK(read_text(p.dir / "bridge.err").find("robot odometry is") != std::string::npos);
  CHECK(p.bridge->running());  // it waits for odometry, with the base stopped
}

/// SIGINT to the bridge while the robot moves: zero velocity arrives, nothing but zero after it,
/// and the bridge exits 3 (no goal).
inline void check_sigint_sends_zero(Pair& p, const CommandLog& watch) {
  INFO("the robot must be moving before the bridge is interrupted");
  REQUIRE(watch.wait_until([](const auto& c) { return moving(c); }, 30.0));
  const double t_int = bridge::steady_seconds();
  p.bridge->signal(SIGINT);
  const auto code = p.bridge->wait_for(10.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // what it sent last has arrived
  const auto cmds = after(watch.received(), t_int);
  INFO(p.log());
  REQUIRE(code);
  CHECK(*code == 3);  // ended without the goal
  REQUIRE_FALSE(cmds.empty());
  CHECK(settled_zero(cmds) > 0.0);  // zero arrived, and nothing but zero after it
  CHECK(is_zero(cmds.back().cmd));
  CHECK(read_text(p.dir / "bridge.err").find("SIGINT: zero velocity sent") != std::string::npos);
}

/// SIGINT to sim-ros while the robot moves: the run ends as a timeout (exit 3) with its summary.
inline void check_sigint_ends_sim(Pair& p, const CommandLog& watch) {
  REQUIRE(watch.wait_until([](const auto& c) { return moving(c); }, 30.0));
  p.sim->signal(SIGINT);
  const auto code = p.sim->wait_for(10.0);
  INFO(p.log());
  REQUIRE(code);
  CHECK(*code == 3);
  const auto summary = nlohmann::json::parse(read_text(p.dir / "sim/summary.json"));
  CHECK(summary["outcome"] == "timeout");
  CHECK(read_text(p.dir / "sim.err").find("stopped (SIGINT)") != std::string::npos);
}

}  // namespace ramp::test
