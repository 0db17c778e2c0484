// `ramp sim-ros` and `ramp bridge` over a real roscore: the robot reaches the goal; killing
// sim-ros makes the bridge command zero velocity, and nothing else; SIGINT to the bridge
// publishes zero velocity before it exits, also when a library started threads that block no
// signal (LD_PRELOAD); SIGINT to sim-ros ends its run as a timeout. Each test starts both as
// child processes (stopped by their guards on every way out) on this process's roscore, with
// topics of its own; the checks are bridge_pair.hpp's, the same over ROS 2
// (test_ros2_bridge.cpp). No assertion is on elapsed time (bridge_pair.hpp says what is
// measured instead).

#ifdef RAMP_HAVE_ROS

#define CATCH_CONFIG_EXTERNAL_INTERFACES  // the listener that stops roscore
#include <catch2/catch.hpp>

#include "bridge_pair.hpp"
#include "ros_fixture.hpp"

using namespace ramp;
using namespace ramp::test;

using ramp::test::RosCoreCleanup;
CATCH_REGISTER_LISTENER(RosCoreCleanup)

TEST_CASE("bridge over ROS: the robot reaches the goal of a one-obstacle scenario without collision",
          "[bridge][ros][pair]") {
  RosCore* core = RosCore::get();
  if (!core) {
    WARN(RosCore::why_absent());
    return;
  }
  CommandWatch watch("/goal/cmd_vel");
  Pair p(1, core->env(), core->env(), "goal");
  check_reaches_goal(p, watch);
}

TEST_CASE("bridge over ROS: killing sim-ros makes the bridge command zero velocity, and only zero",
          "[bridge][ros][pair]") {
  RosCore* core = RosCore::get();
  if (!core) {
    WARN(RosCore::why_absent());
    return;
  }
  CommandWatch watch("/kill/cmd_vel");
  Pair p(1, core->env(), core->env(), "kill");
  check_kill_gives_zero(p, watch);
}

TEST_CASE("bridge over ROS: SIGINT to the bridge publishes zero velocity before it exits", "[bridge][ros][pair]") {
  RosCore* core = RosCore::get();
  if (!core) {
    WARN(RosCore::why_absent());
    return;
  }
  CommandWatch watch("/sigint/cmd_vel");
  Pair p(1, core->env(), core->env(), "sigint");
  check_sigint_sends_zero(p, watch);
}

TEST_CASE("bridge over ROS: SIGINT sends zero also when a library started threads that block no signal",
          "[bridge][ros][pair]") {
  RosCore* core = RosCore::get();
  if (!core) {
    WARN(RosCore::why_absent());
    return;
  }
  CommandWatch watch("/sigint_stray/cmd_vel");
  Pair p(1, core->env(), with_stray_threads(core->env()), "sigint_stray");
  check_sigint_sends_zero(p, watch);
}

TEST_CASE("sim-ros over ROS: SIGINT ends the run as a timeout with its summary, also with stray threads",
          "[bridge][ros][pair]") {
  RosCore* core = RosCore::get();
  if (!core) {
    WARN(RosCore::why_absent());
    return;
  }
  CommandWatch watch("/simint/cmd_vel");
  Pair p(1, with_stray_threads(core->env()), core->env(), "simint");
  check_sigint_ends_sim(p, watch);
}

#endif  // RAMP_HAVE_ROS
