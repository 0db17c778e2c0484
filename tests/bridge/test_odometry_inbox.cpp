// The odometry inbox every transport shares: messages placed in the world by each body's
// odometry frame, aged by their stamps, kept by body; non-finite ones dropped.

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "bridge/odometry_inbox.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;
using namespace ramp::bridge;

namespace {

sim::Scenario scenario(std::vector<std::string> sets = {}) {
  const char* text = R"(name: inbox
world: {size: [4, 4]}
robot: {start: [1.0, 0.5, 1.5707963267948966], goal: [3, 3]}
obstacles:
  - {name: wall, start: [2, 2, 0], static: true}
  - {name: ob1, start: [3.0, 3.0, 3.141592653589793]}
)";
  const auto r = sim::load_scenario_text(text, "inbox.yaml", sets);
  REQUIRE(r.errors.empty());
  return *r.scenario;
}

constexpr double kNow = 1.7e9;  ///< the transport's ROS clock in these tests [s since the epoch]

PlanarOdometry at(double x, double y, double yaw, double stamp = 0.0) {
  PlanarOdometry m;
  m.stamp = stamp;
  m.x = x;
  m.y = y;
  m.q = quaternion_of_yaw(yaw);
  m.v = 0.2;
  m.w = -0.1;
  return m;
}

}  // namespace

TEST_CASE("odometry inbox: poses in the world by the start pose, the body's twist kept", "[bridge][inbox]") {
  const sim::Scenario sc = scenario();
  OdometryInbox in(sc, [] { return kNow; });
  CHECK(in.robot().seq == 0);
  in.robot_message(at(1.0, 0.0, 0.0));  // 1 m ahead of a robot that started facing +y
  const OdometrySample r = in.robot();
  CHECK(r.seq == 1);
  CHECK(r.state.pose.x == Approx(1.0).margin(1e-12));
  CHECK(r.state.pose.y == Approx(1.5).margin(1e-12));
  CHECK(r.state.pose.theta == Approx(kPi / 2).margin(1e-12));
  CHECK(r.state.v == 0.2);
  CHECK(r.state.w == -0.1);
  CHECK(r.state.t == r.received);  // no stamp: measured when it arrived

  in.obstacle_message(1, at(0.5, 0.0, 0.0));
  in.obstacle_message(1, at(1.0, 0.0, 0.0));
  std::vector<ObstacleSample> obs;
  in.obstacles(obs);
  REQUIRE(obs.size() == 1);  // the latest of each obstacle
  CHECK(obs[0].index == 1);
  CHECK(obs[0].state.pose.x == Approx(2.0).margin(1e-12));
  CHECK(obs[0].state.pose.y == Approx(3.0).margin(1e-12));
}

TEST_CASE("odometry inbox: stamps age the samples unless use_stamps is false", "[bridge][inbox]") {
  const sim::Scenario sc = scenario();
  OdometryInbox in(sc, [] { return kNow; });
  in.robot_message(at(0.0, 0.0, 0.0, kNow - 0.25));
  CHECK(in.robot().received - in.robot().state.t == Approx(0.25).margin(1e-6));
  in.robot_message(at(0.0, 0.0, 0.0, kNow + 5.0));  // a stamp in the future: as if now
  CHECK(in.robot().state.t == in.robot().received);

  const sim::Scenario arrival = scenario({"bridge.use_stamps=false"});
  OdometryInbox by_arrival(arrival, [] { return kNow; });
  by_arrival.robot_message(at(0.0, 0.0, 0.0, kNow - 0.25));
  CHECK(by_arrival.robot().state.t == by_arrival.robot().received);
}

TEST_CASE("odometry inbox: odom_origin first takes the first message as the start pose", "[bridge][inbox]") {
  const sim::Scenario sc = scenario({"bridge.odom_origin=first"});
  OdometryInbox in(sc, [] { return kNow; });
  in.robot_message(at(5.0, 5.0, 1.0));
  CHECK(in.robot().state.pose.x == Approx(1.0).margin(1e-12));
  CHECK(in.robot().state.pose.y == Approx(0.5).margin(1e-12));
  in.robot_message(at(5.0, 5.0, 1.0 + kPi / 2));  // turned a quarter left where it stands
  CHECK(in.robot().state.pose.x == Approx(1.0).margin(1e-12));
  CHECK(in.robot().state.pose.theta == Approx(kPi).margin(1e-12));
}

TEST_CASE("odometry inbox: a message with a non-finite value is dropped", "[bridge][inbox]") {
  const sim::Scenario sc = scenario();
  OdometryInbox in(sc, [] { return kNow; });
  in.robot_message(at(0.0, 0.0, 0.0));
  PlanarOdometry bad = at(0.3, 0.0, 0.0);
  bad.w = std::numeric_limits<double>::quiet_NaN();
  in.robot_message(bad);
  CHECK(in.robot().seq == 1);
  CHECK(in.robot().state.pose.y == Approx(0.5).margin(1e-12));
  bad = at(0.3, 0.0, 0.0);
  bad.q.z = std::numeric_limits<double>::infinity();
  in.obstacle_message(1, bad);
  std::vector<ObstacleSample> obs;
  in.obstacles(obs);
  CHECK(obs.empty());
}
