// `ramp sim-ros` and `ramp bridge` through the binary, the ways that need no roscore and no
// peer: without ROS 1 or ROS 2 they exist and say so (exit 2); with it, bad input (a
// clairvoyant planner for the bridge too) is exit 2 and a missing master exit 1.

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
    CHECK(r.err.find("built without ROS 1") != std::string::npos);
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

TEST_CASE("sim-ros and bridge: --ros is 1 or 2", "[bridge][cli]") {
  for (const char* cmd : {"sim-ros", "bridge"}) {
    const Result r = run_ramp(std::string(cmd) + " --ros 3 scenarios/crossing.yaml");
    INFO(cmd << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find("--ros") != std::string::npos);
  }
}

#ifdef RAMP_HAVE_ROS

TEST_CASE("sim-ros and bridge over ROS 1: TwistStamped commands need --ros 2 (exit 2)", "[bridge][cli]") {
  TempDir d;
  for (const char* cmd : {"sim-ros", "bridge"}) {
    const Result r = run_ramp(std::string(cmd) + " scenarios/crossing.yaml --set bridge.cmd_type=twist_stamped --out " +
                              (d / "out"));
    INFO(cmd << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find("bridge.cmd_type: twist_stamped needs --ros 2") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(d / "out"));
  }
}

#endif

#ifndef RAMP_HAVE_ROS2

TEST_CASE("without ROS 2, sim-ros and bridge --ros 2 explain and exit 2", "[bridge][cli]") {
  for (const char* cmd : {"sim-ros", "bridge"}) {
    const Result r = run_ramp(std::string(cmd) + " --ros 2 scenarios/crossing.yaml");
    INFO(cmd << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find("built without ROS 2") != std::string::npos);
  }
}

#else

TEST_CASE("sim-ros and bridge over ROS 2: a bad ROS_DOMAIN_ID or a topic ROS 2 refuses is exit 2, nothing written",
          "[bridge][cli][ros2]") {
  TempDir d;
  for (const char* cmd : {"sim-ros", "bridge"}) {
    Child c({ramp_binary(), cmd, "--ros", "2", "scenarios/crossing.yaml", "--out", d / "out"}, {"ROS_DOMAIN_ID=300"},
            d / "out.txt", d / "err.txt");
    const auto code = c.wait_for(30.0);
    const std::string err = read_text(d.path / "err.txt");
    INFO(cmd << ": " << err);
    REQUIRE(code);
    CHECK(*code == 2);
    CHECK(err.find("ROS_DOMAIN_ID '300' is not a ROS 2 domain id (an integer 0 to 232)") != std::string::npos);
    const Result bad_name =
        run_ramp(std::string(cmd) + " --ros 2 scenarios/crossing.yaml --set bridge.cmd_vel=/robot/2nd/cmd_vel --out " +
                 (d / "out"));
    INFO(cmd << ": " << bad_name.err);
    CHECK(bad_name.code == 2);
    CHECK(bad_name.err.find("bridge.cmd_vel: '/robot/2nd/cmd_vel' (/robot/2nd/cmd_vel) is not a ROS 2 topic name: "
                            "token '2nd' starts with a digit") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(d / "out"));
  }
}

TEST_CASE("sim-ros and bridge over ROS 2: a Cyclone DDS configuration it cannot use is exit 1 with a message",
          "[bridge][cli][ros2]") {
  TempDir d;
  for (const char* cmd : {"sim-ros", "bridge"}) {
    Child c({ramp_binary(), cmd, "--ros", "2", "scenarios/crossing.yaml", "--out", d / "out"},
            {"CYCLONEDDS_URI=file://" + (d / "missing.xml"), "ROS_DOMAIN_ID=7"}, d / "out.txt", d / "err.txt");
    const auto code = c.wait_for(30.0);
    const std::string err = read_text(d.path / "err.txt");
    INFO(cmd << ": " << err);
    REQUIRE(code);
    CHECK(*code == 1);
    CHECK(err.find("cannot join DDS domain 7 (is CYCLONEDDS_URI a valid configuration?)") != std::string::npos);
  }
}

#endif
