// ROS 2's graph for the DDS transport: ROS_DOMAIN_ID as ROS 2 reads it, topic mangling in the
// namespace, what a scenario must be to run over ROS 2, and builtin_interfaces/Time of a stamp.

#ifdef RAMP_HAVE_ROS2

#include <cstdlib>

#include <catch2/catch.hpp>

#include "bridge/ros2/ros2_graph.hpp"
#include "bridge/ros2/ros2_messages.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;
using namespace ramp::bridge::ros2;

namespace {
/// Sets an environment variable for a scope and restores it after.
struct Env {
  std::string key, old;
  bool had;
  Env(const std::string& k, const char* v) : key(k) {
    const char* o = std::getenv(k.c_str());
    had = o != nullptr;
    if (had) old = o;
    if (v) ::setenv(k.c_str(), v, 1);
    else ::unsetenv(k.c_str());
  }
  ~Env() {
    if (had) ::setenv(key.c_str(), old.c_str(), 1);
    else ::unsetenv(key.c_str());
  }
};
}  // namespace

TEST_CASE("ROS 2 graph: ROS_DOMAIN_ID, 0 when unset or empty, else an integer 0 to 232", "[bridge][ros2]") {
  std::string why;
  CHECK(domain_id(nullptr, why) == 0);
  CHECK(domain_id("", why) == 0);
  CHECK(domain_id("0", why) == 0);
  CHECK(domain_id("42", why) == 42);
  CHECK(domain_id("232", why) == 232);
  for (const char* bad : {"233", "-1", "7x", " 7", "1000", "robot"}) {
    INFO(bad);
    why.clear();
    CHECK_FALSE(domain_id(bad, why));
    CHECK(why == std::string("ROS_DOMAIN_ID '") + bad + "' is not a ROS 2 domain id (an integer 0 to 232)");
  }
}

TEST_CASE("ROS 2 graph: topics mangled as ROS 2 does, relative ones in ROS_NAMESPACE", "[bridge][ros2]") {
  {
    const Env ns("ROS_NAMESPACE", nullptr);
    CHECK(dds_topic("/cmd_vel", "ramp_bridge") == "rt/cmd_vel");
    CHECK(dds_topic("cmd_vel", "ramp_bridge") == "rt/cmd_vel");
    CHECK(dds_topic("~status", "ramp_bridge") == "rt/ramp_bridge/status");
  }
  const Env ns("ROS_NAMESPACE", "/robot1");
  CHECK(dds_topic("cmd_vel", "ramp_bridge") == "rt/robot1/cmd_vel");
  CHECK(dds_topic("/odom", "ramp_bridge") == "rt/odom");
}

TEST_CASE("ROS 2 graph: a scenario's problems over ROS 2", "[bridge][ros2]") {
  const Env ns("ROS_NAMESPACE", nullptr);
  const auto r = sim::load_scenario_text(
      "name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"
      "obstacles: [{name: ob1, start: [3, 1, 0]}]\nbridge: {obstacle_odom: {ob1: /lab/1st/odom}}\n",
      "t.yaml");
  REQUIRE(r.errors.empty());
  {
    const Env d("ROS_DOMAIN_ID", "7");
    const auto p = problems(*r.scenario, "ramp_bridge");
    REQUIRE(p.size() == 1);
    CHECK(p[0] == "bridge.obstacle_odom.ob1: '/lab/1st/odom' (/lab/1st/odom) is not a ROS 2 topic name: "
                  "token '1st' starts with a digit");
  }
  const Env d("ROS_DOMAIN_ID", "300");
  const auto p = problems(*r.scenario, "ramp_bridge");
  REQUIRE(p.size() == 2);
  CHECK(p[0] == "ROS_DOMAIN_ID '300' is not a ROS 2 domain id (an integer 0 to 232)");
}

TEST_CASE("ROS 2 messages: builtin_interfaces/Time of a stamp, to the nanosecond", "[bridge][ros2]") {
  const auto t = time_of(1712345678.5);
  CHECK(t.sec == 1712345678);
  CHECK(t.nanosec == 500000000u);
  const auto z = time_of(0.0);
  CHECK(z.sec == 0);
  CHECK(z.nanosec == 0u);
  const auto carry = time_of(41.9999999999);  // rounds up into the next second
  CHECK(carry.sec == 42);
  CHECK(carry.nanosec == 0u);
  CHECK(seconds_of(time_of(1712345678.25)) == 1712345678.25);
}

#endif  // RAMP_HAVE_ROS2
