// The scenario's bridge: block (topics and rates of `ramp bridge` and `ramp sim-ros`):
// defaults, every key, each class of error with its position, overrides, documentation.
// Columns are counted by hand from the texts below (1-based).

#include <fstream>
#include <sstream>

#include "sim/scenario/format_tree.hpp"
#include "test_scenario_helpers.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

namespace {

// Lines 1-7: a valid scenario with two moving obstacles and a static one.
const std::string kBase = kMinimal +
    "obstacles:\n"
    "  - {name: ob1, start: [3, 1, 0]}\n"
    "  - {name: ob-2, start: [1, 3, 0]}\n"
    "  - {name: wall, start: [2, 2, 0], static: true}\n";

}  // namespace

TEST_CASE("bridge: defaults without a bridge block", "[scenario][bridge]") {
  const Scenario s = loads(kBase);
  const BridgeSpec& b = s.bridge;
  CHECK(b.node == "ramp_bridge");
  CHECK(b.cmd_vel == "cmd_vel");
  CHECK(b.odom == "odom");
  // One entry per obstacle: "<name>/odom" with '-' made '_'; none for the static one.
  CHECK(b.obstacle_odom == std::vector<std::string>{"ob1/odom", "ob_2/odom", ""});
  CHECK(b.command_hz == 20.0);
  CHECK(b.stale_timeout == 0.2);
  CHECK(b.startup_timeout == 10.0);
  CHECK(b.odom_origin == BridgeSpec::OdomOrigin::start);
  CHECK(b.use_stamps);
  CHECK(b.sim_odom_hz == 50.0);
  CHECK(b.sim_command_timeout == 0.6);
  CHECK(b.cmd_type == BridgeSpec::CmdType::twist);
  CHECK(b.odom_qos == BridgeSpec::OdomQos::reliable);
  // An empty block, as other optional blocks, means the defaults.
  CHECK(loads(kBase + "bridge:\n").bridge.cmd_vel == "cmd_vel");
  // A name that starts with a digit gets a prefix (ROS names start with a letter).
  CHECK(loads("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"
              "obstacles: [{name: 7, start: [3, 1, 0]}]\n")
            .bridge.obstacle_odom[0] == "obstacle_7/odom");
}

TEST_CASE("bridge: every key", "[scenario][bridge]") {
  const Scenario s = loads(kBase +
                           "bridge:\n"
                           "  node: turtlebot_ramp\n"
                           "  cmd_vel: /mobile_base/commands/velocity\n"
                           "  odom: /odom\n"
                           "  obstacle_odom: {ob1: /create1/odom, ob-2: ~create2/odom}\n"
                           "  command_hz: 30\n"
                           "  stale_timeout: 0.3\n"
                           "  startup_timeout: 5\n"
                           "  odom_origin: first\n"
                           "  use_stamps: false\n"
                           "  sim_odom_hz: 100\n"
                           "  sim_command_timeout: 0\n"
                           "  cmd_type: twist_stamped\n"
                           "  odom_qos: sensor_data\n");
  const BridgeSpec& b = s.bridge;
  CHECK(b.node == "turtlebot_ramp");
  CHECK(b.cmd_vel == "/mobile_base/commands/velocity");
  CHECK(b.odom == "/odom");
  CHECK(b.obstacle_odom == std::vector<std::string>{"/create1/odom", "~create2/odom", ""});
  CHECK(b.command_hz == 30.0);
  CHECK(b.stale_timeout == 0.3);
  CHECK(b.startup_timeout == 5.0);
  CHECK(b.odom_origin == BridgeSpec::OdomOrigin::first);
  CHECK_FALSE(b.use_stamps);
  CHECK(b.sim_odom_hz == 100.0);
  CHECK(b.sim_command_timeout == 0.0);
  CHECK(b.cmd_type == BridgeSpec::CmdType::twist_stamped);
  CHECK(b.odom_qos == BridgeSpec::OdomQos::sensor_data);
  // Only some obstacles listed: the others keep their defaults.
  CHECK(loads(kBase + "bridge: {obstacle_odom: {ob-2: robot2/odom}}\n").bridge.obstacle_odom ==
        std::vector<std::string>{"ob1/odom", "robot2/odom", ""});
}

TEST_CASE("bridge: errors name the key at its position", "[scenario][bridge][errors]") {
  CHECK_ERROR(only_error(kBase + "bridge: {cmdvel: x}\n"), "t.yaml", 8, 10,
              "unknown key 'cmdvel' in bridge (did you mean 'cmd_vel'? allowed: node, cmd_vel, odom, obstacle_odom,");
  CHECK_ERROR(only_error(kBase + "bridge: 3\n"), "t.yaml", 8, 9, "bridge: expected a map of bridge settings, got '3'");
  CHECK_ERROR(only_error(kBase + "bridge: {node: my/node}\n"), "t.yaml", 8, 16,
              "bridge.node: 'my/node' is not a ROS node name");
  for (const char* bad : {"'2cmd'", "'a b'", "'a//b'", "'a/'", "'/'", "'~'", "''", "'a-b'"}) {
    INFO(bad);
    CHECK_ERROR(only_error(kBase + "bridge: {cmd_vel: " + bad + "}\n"), "t.yaml", 8, 19, "is not a ROS topic name");
  }
  CHECK_ERROR(only_error(kBase + "bridge: {odom: [1]}\n"), "t.yaml", 8, 16, "bridge.odom: expected text, got a list");
  CHECK_ERROR(only_error(kBase + "bridge: {obstacle_odom: {ob3: x}}\n"), "t.yaml", 8, 26,
              "unknown obstacle 'ob3' in bridge.obstacle_odom (did you mean 'ob1'? allowed: ob1, ob-2, wall)");
  CHECK_ERROR(only_error(kBase + "bridge: {obstacle_odom: {wall: x}}\n"), "t.yaml", 8, 32,
              "bridge.obstacle_odom.wall: obstacle 'wall' is static: the bridge takes it from the scenario");
  CHECK_ERROR(only_error(kBase + "bridge: {obstacle_odom: [x]}\n"), "t.yaml", 8, 25,
              "bridge.obstacle_odom: expected a map of obstacle name to topic, got a list");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"
                         "bridge: {obstacle_odom: {x: y}}\n"),
              "t.yaml", 4, 26, "unknown obstacle 'x' in bridge.obstacle_odom: the scenario has none");
  CHECK_ERROR(only_error(kBase + "bridge: {command_hz: 0}\n"), "t.yaml", 8, 22,
              "bridge.command_hz: must be between 1 and 1000, got 0");
  CHECK_ERROR(only_error(kBase + "bridge: {stale_timeout: -1}\n"), "t.yaml", 8, 25,
              "bridge.stale_timeout: must be between 0.01 and 60, got -1");
  CHECK_ERROR(only_error(kBase + "bridge: {startup_timeout: .inf}\n"), "t.yaml", 8, 27,
              "bridge.startup_timeout: must be a finite number");
  CHECK_ERROR(only_error(kBase + "bridge: {odom_origin: zero}\n"), "t.yaml", 8, 23,
              "bridge.odom_origin: unknown origin 'zero' (one of start, first)");
  CHECK_ERROR(only_error(kBase + "bridge: {use_stamps: yes}\n"), "t.yaml", 8, 22,
              "bridge.use_stamps: expected true or false, got 'yes'");
  CHECK_ERROR(only_error(kBase + "bridge: {sim_command_timeout: -0.1}\n"), "t.yaml", 8, 31,
              "bridge.sim_command_timeout: must be between 0 and 60, got -0.1");
}

TEST_CASE("bridge: errors in the ROS 2 keys name the key at its position", "[scenario][bridge][errors]") {
  CHECK_ERROR(only_error(kBase + "bridge: {cmd_type: TwistStamped}\n"), "t.yaml", 8, 20,
              "bridge.cmd_type: unknown type 'TwistStamped' (one of twist, twist_stamped)");
  CHECK_ERROR(only_error(kBase + "bridge: {odom_qos: best_effort}\n"), "t.yaml", 8, 20,
              "bridge.odom_qos: unknown QoS 'best_effort' (one of reliable, sensor_data)");
  CHECK_ERROR(only_error(kBase + "bridge: {odom_qos: [reliable]}\n"), "t.yaml", 8, 20,
              "bridge.odom_qos: expected text, got a list");
}

TEST_CASE("bridge: rates that do not fit together", "[scenario][bridge][errors]") {
  CHECK_ERROR(only_error(kBase + "sim: {physics_hz: 40}\nbridge: {sim_odom_hz: 50}\n"), "t.yaml", 9, 23,
              "bridge.sim_odom_hz: 50 Hz is faster than the physics step rate sim.physics_hz 40 Hz");
  CHECK_ERROR(only_error(kBase + "bridge: {sim_odom_hz: 5}\n"), "t.yaml", 8, 23,
              "bridge.sim_odom_hz: 5 Hz gives fewer than two messages per bridge.stale_timeout 0.2 s");
  CHECK(loads(kBase + "bridge: {sim_odom_hz: 5, stale_timeout: 0.5}\n").bridge.sim_odom_hz == 5.0);
}

TEST_CASE("bridge: every topic is its own", "[scenario][bridge][errors]") {
  // The default it clashes with is reported at the bridge key.
  CHECK_ERROR(only_error(kBase + "bridge: {cmd_vel: odom}\n"), "t.yaml", 8, 1, "bridge: topic 'odom' is used twice");
  CHECK_ERROR(only_error(kBase + "bridge: {cmd_vel: x, odom: /x}\n"), "t.yaml", 8, 28,
              "bridge: topic '/x' is used twice");
  CHECK_ERROR(only_error(kBase + "bridge: {obstacle_odom: {ob-2: ob1/odom}}\n"), "t.yaml", 8, 32,
              "bridge: topic 'ob1/odom' is used twice");
  // Default topics of two names that differ only in a '-' and a '_': reported at the second name.
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"
                         "obstacles:\n  - {name: a-1, start: [3, 1, 0]}\n  - {name: a_1, start: [1, 3, 0]}\n"),
              "t.yaml", 6, 12, "bridge: topic 'a_1/odom' is used twice");
  // A duplicate obstacle name is reported once, as itself.
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"
                         "obstacles:\n  - {name: a, start: [3, 1, 0]}\n  - {name: a, start: [1, 3, 0]}\n"),
              "t.yaml", 6, 12, "duplicate obstacle name 'a'");
}

TEST_CASE("bridge: --set overrides, obstacle topics by name", "[scenario][bridge][overrides]") {
  const Scenario s =
      loads(kBase, {"bridge.cmd_vel=/cmd", "bridge.obstacle_odom.ob-2=/two/odom", "bridge.command_hz=10"});
  CHECK(s.bridge.cmd_vel == "/cmd");
  CHECK(s.bridge.obstacle_odom[1] == "/two/odom");
  CHECK(s.bridge.command_hz == 10.0);
  CHECK(loads(kBase, {"bridge.cmd_type=twist_stamped"}).bridge.cmd_type == BridgeSpec::CmdType::twist_stamped);
  CHECK_ERROR(only_error(kBase, {"bridge.obstacle_odom.nope=/x"}), "--set", 1, 22,
              "unknown obstacle 'nope' in bridge.obstacle_odom");
  CHECK_ERROR(only_error(kBase, {"bridge.speed=1"}), "--set", 1, 8, "unknown key 'speed' in bridge");
}

TEST_CASE("scenarios/README.md documents every key of the bridge block", "[scenario][bridge][readme]") {
  std::ifstream in(std::string(RAMP_SOURCE_DIR) + "/scenarios/README.md", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string readme = ss.str();
  REQUIRE(readme.find("## `bridge`") != std::string::npos);
  CHECK(readme.find("| `bridge` |") != std::string::npos);  // in the top-level table
  for (const auto& key : format::root().find("bridge")->block->keys()) {
    INFO(key);
    CHECK(readme.find("| `" + key + "` |") != std::string::npos);
  }
}
