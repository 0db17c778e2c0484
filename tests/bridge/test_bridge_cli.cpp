// `ramp sim-ros` and `ramp bridge` through the binary, the ways that need no roscore: without
// ROS they exist and say so (exit 2); with it, bad input (a clairvoyant planner for the bridge
// too) is exit 2 and a missing master exit 1.

#include <catch2/catch.hpp>

#include "child_process.hpp"
#include "../run_binary.hpp"

using namespace ramp::test;

TEST_CASE("ramp --help lists sim-ros and bridge", "[bridge][cli]") {
  const Result r = run_ramp("--help");
  CHECK(r.code == 0);
  CHECK(r.out.find("sim-ros") != std::string::npos);
  CHECK(r.out.find("bridge") != std::string::npos);
}

#ifndef RAMP_HAVE_ROS

TEST_CASE("without ROS, sim-ros and bridge explain and exit 2", "[bridge][cli]") {
  for (const char* cmd : {"sim-ros", "bridge"}) {
    const Result r = run_ramp(std::string(cmd) + " scenarios/crossing.yaml");
    INFO(cmd << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find("built without ROS") != std::string::npos);
  }
}

#else

TEST_CASE("sim-ros and bridge: a bad scenario is exit 2 and nothing runs", "[bridge][cli]") {
  TempDir d;
  std::ofstream(d / "bad.yaml") << "name: bad\nworld: {size: [2, 2]}\nrobot: {start: [0.5, 0.5, 0], goal: [1.5, 1.5]}\n"
                                   "bridge: {cmd_vel: 'not a topic'}\n";
  for (const char* cmd : {"sim-ros", "bridge"}) {
    const Result r = run_ramp(std::string(cmd) + " " + (d / "bad.yaml") + " --out " + (d / "out"));
    INFO(cmd << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find("bad.yaml:4:19: bridge.cmd_vel: 'not a topic' is not a ROS topic name") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(d / "out"));
  }
}

TEST_CASE("bridge: a clairvoyant planner (the oracle) is refused, exit 2, nothing written", "[bridge][cli]") {
  TempDir d;
  const Result r = run_ramp("bridge scenarios/bridge-lab.yaml --mode oracle --out " + (d / "out"));
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK(r.err.find("planner 'oracle' is clairvoyant") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d / "out"));
}

TEST_CASE("sim-ros and bridge: no ROS master is exit 1 with a message", "[bridge][cli]") {
  TempDir d;
  for (const char* cmd : {"sim-ros", "bridge"}) {
    // A port nothing listens on: the master is "down" for startup_timeout, then the command gives up.
    Child c({ramp_binary(), cmd, "scenarios/crossing.yaml", "--set", "bridge.startup_timeout=0.5", "--out", d / "out"},
            {"ROS_MASTER_URI=http://127.0.0.1:9", "ROS_IP=127.0.0.1", "ROS_HOME=" + d.path.string(),
             "ROS_LOG_DIR=" + d.path.string()},
            d / "out.txt", d / "err.txt");
    const auto code = c.wait_for(30.0);
    INFO(cmd << ": " << read_text(d.path / "err.txt"));
    REQUIRE(code);
    CHECK(*code == 1);
    CHECK(read_text(d.path / "err.txt").find("no ROS master at http://127.0.0.1:9") != std::string::npos);
  }
}

#endif
