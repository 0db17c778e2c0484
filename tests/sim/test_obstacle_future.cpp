// The oracle's view of the world: the obstacles' future recorded without the robot is exactly
// what they do in a run as long as the robot touches none of them; a plant without the robot's
// body; a plant without the robot's motion error.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "sim/executive.hpp"
#include "sim/obstacle_future_recorder.hpp"
#include "sim/plant.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;
using namespace ramp::sim;

namespace {

Scenario bundled(const std::string& name) {
  const auto r = load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  REQUIRE(r.scenario);
  return *r.scenario;
}

/// Index of the first frame after the robot's first contact, or the frame count.
std::size_t until_contact(const RunResult& r, double dt) {
  for (const Event& e : r.recording.events)
    if (e.kind == Event::Kind::collision) return static_cast<std::size_t>(std::lround(e.t / dt));
  return r.recording.frames.size();
}

}  // namespace

TEST_CASE("the recorded future is what the obstacles do in a run until the robot touches one", "[sim][oracle]") {
  for (const char* name : {"paper-three-dynamic", "paper-two-dynamic-one-static", "warehouse-aisle", "head-on"}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      for (const char* mode : {"hybrid", "direct"}) {
        Scenario sc = bundled(name);
        sc.seed = seed;
        sc.planner.mode = mode;
        const auto fut = record_obstacle_future(sc);
        const RunResult run = run_scenario(sc);
        INFO(name << " seed " << seed << " " << mode << ": " << run.summary.outcome);
        const auto& frames = run.recording.frames;
        REQUIRE(fut->count() == static_cast<int>(sc.obstacles.size()));
        REQUIRE(fut->step_count == static_cast<int>(std::lround(sc.duration / fut->dt)) + 1);
        REQUIRE(frames.size() <= static_cast<std::size_t>(fut->step_count));
        const std::size_t n = until_contact(run, fut->dt);
        for (std::size_t k = 0; k < n; ++k) {
          for (int i = 0; i < fut->count(); ++i) {
            const Pose& a = frames[k].bodies[i + 1].pose;
            const Pose& b = fut->pose(static_cast<int>(k), i);
            INFO("step " << k << " obstacle " << i);
            REQUIRE(a.x == b.x);
            REQUIRE(a.y == b.y);
            REQUIRE(a.theta == b.theta);
          }
        }
      }
    }
  }
}

TEST_CASE("a plant without the robot's body: nothing touches it, it stays where it started", "[sim][oracle]") {
  // head-on: the obstacle drives along the robot's line, through its start pose.
  Scenario sc = bundled("head-on");
  PlantOptions opt;
  opt.robot_body = false;
  Plant plant(sc, opt);
  const Pose start = plant.kinematics(0).pose;
  double closest = 1e9;
  while (!plant.ended()) {
    plant.step(Twist{0.3, 0.5});
    REQUIRE(plant.new_contacts().empty());
    const Pose o = plant.kinematics(1).pose;
    closest = std::min(closest, std::hypot(o.x - start.x, o.y - start.y));
  }
  CHECK(closest < 0.05);  // the obstacle went right through where the robot stands
  CHECK(plant.collisions() == 0);
  CHECK(plant.kinematics(0).pose.x == start.x);
  CHECK(plant.kinematics(0).pose.y == start.y);
  CHECK(plant.body_count() == 2);
}

TEST_CASE("a plant without the robot's motion error: it moves as commanded, odometry is ground truth", "[sim][oracle]") {
  Scenario sc = bundled("empty");
  sc.robot.motion_error.wheel_bias = {0.9, 1.1};
  sc.robot.motion_error.wheel_noise = 0.05;
  sc.robot.motion_error.odometry = {0.05, 0.05};
  const auto drive = [&](bool error) {
    PlantOptions opt;
    opt.motion_error = error;
    Plant plant(sc, opt);
    for (int k = 0; k < 500; ++k) plant.step(Twist{0.3, 0.0});
    return std::make_pair(plant.kinematics(0), plant.odometry());
  };
  const auto [exact, exact_odom] = drive(false);
  CHECK(std::abs(wrap_angle(exact.pose.theta - sc.robot.start.theta)) < 1e-6);  // straight on
  CHECK(exact.v == Approx(0.3).margin(1e-6));
  CHECK(exact_odom.pose.x == exact.pose.x);
  CHECK(exact_odom.pose.y == exact.pose.y);
  const auto [biased, biased_odom] = drive(true);
  CHECK(std::abs(wrap_angle(biased.pose.theta - sc.robot.start.theta)) > 0.1);  // the bias turns it
  CHECK(biased_odom.pose.x != biased.pose.x);
}
