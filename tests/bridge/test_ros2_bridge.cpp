// `ramp sim-ros --ros 2` and `ramp bridge --ros 2` over DDS on loopback (dds_fixture.hpp: the
// tests' own Cyclone DDS configuration and domain): the robot reaches the goal, with Twist and
// with TwistStamped commands and sensor-data odometry; killing sim-ros makes the bridge command
// zero velocity, and nothing else; SIGINT to the bridge writes zero velocity before it exits;
// a bridge in another domain hears nothing and is not heard (ROS_DOMAIN_ID). The checks are
// bridge_pair.hpp's, the same as over ROS 1 (test_ros_bridge.cpp); no assertion is on elapsed time.

#ifdef RAMP_HAVE_ROS2

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "bridge_pair.hpp"
#include "dds_fixture.hpp"

using namespace ramp;
using namespace ramp::test;

TEST_CASE("bridge over ROS 2: the robot reaches the goal of a one-obstacle scenario without collision",
          "[bridge][ros2][pair]") {
  const DdsLoopback& dds = DdsLoopback::get();
  DdsCommandWatch watch("/goal2/cmd_vel");
  Pair p(2, dds.env(), dds.env(), "goal2");
  check_reaches_goal(p, watch);
}

TEST_CASE("bridge over ROS 2: TwistStamped commands and sensor-data odometry reach the goal too",
          "[bridge][ros2][pair]") {
  const DdsLoopback& dds = DdsLoopback::get();
  DdsCommandWatch watch("/stamped2/cmd_vel", true);
  Pair p(2, dds.env(), dds.env(), "stamped2", "  cmd_type: twist_stamped\n  odom_qos: sensor_data\n");
  check_reaches_goal(p, watch);
}

TEST_CASE("bridge over ROS 2: killing sim-ros makes the bridge command zero velocity, and only zero",
          "[bridge][ros2][pair]") {
  const DdsLoopback& dds = DdsLoopback::get();
  DdsCommandWatch watch("/kill2/cmd_vel");
  Pair p(2, dds.env(), dds.env(), "kill2");
  check_kill_gives_zero(p, watch);
}

TEST_CASE("bridge over ROS 2: SIGINT to the bridge writes zero velocity before it exits", "[bridge][ros2][pair]") {
  const DdsLoopback& dds = DdsLoopback::get();
  DdsCommandWatch watch("/sigint2/cmd_vel");
  Pair p(2, dds.env(), dds.env(), "sigint2");
  check_sigint_sends_zero(p, watch);
}

TEST_CASE("bridge over ROS 2: SIGINT writes zero also when a library started threads that block no signal",
          "[bridge][ros2][pair]") {
  const DdsLoopback& dds = DdsLoopback::get();
  DdsCommandWatch watch("/sigint_stray2/cmd_vel");
  Pair p(2, dds.env(), with_stray_threads(dds.env()), "sigint_stray2");
  check_sigint_sends_zero(p, watch);
}

TEST_CASE("bridge over ROS 2: a bridge in another ROS_DOMAIN_ID hears no odometry and is not heard",
          "[bridge][ros2][pair]") {
  const DdsLoopback& dds = DdsLoopback::get();
  REQUIRE(dds.spare_domain() != dds.domain());
  DdsCommandWatch watch("/domain2/cmd_vel"), spare("/domain2/cmd_vel", false, dds.spare_domain());
  Pair p(2, dds.env(), dds.env(dds.spare_domain()), "domain2", "  startup_timeout: 1.5\n");
  const auto code = p.bridge->wait_for(30.0);
  INFO(p.log());
  REQUIRE(code);
  CHECK(*code == 3);
  const auto report = nlohmann::json::parse(read_text(p.dir / "bridge/bridge.json"));
  CHECK(report["outcome"] == "no_odometry");
  CHECK(watch.received().empty());
  // Its zeros did go out, in its own domain.
  spare.wait_until([](const auto& c) { return !c.empty(); }, 2.0);
  const auto there = spare.received();
  CHECK_FALSE(there.empty());
  CHECK(std::all_of(there.begin(), there.end(), [](const auto& r) { return is_zero(r.cmd); }));
  CHECK(p.sim->running());  // still waiting for its first command
}

#endif  // RAMP_HAVE_ROS2
