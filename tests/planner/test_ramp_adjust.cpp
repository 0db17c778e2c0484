// Adjust (Sec. III-D1) offsets the population by the robot's deviation from its trajectory;
// the goal is a place in the world and must not move with those offsets.

#include <catch2/catch.hpp>

#include <cmath>

#include "planner/planner_params.hpp"
#include "planner/profile.hpp"
#include "planner/ramp/ramp_planner.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

struct Outcome {
  bool goal_reached{false};
  double distance{0.0};  ///< from the goal at the end [m]
};

/// A lockstep run without obstacles on a unicycle base that drives `slip` of the commanded
/// speed, with exact odometry: the robot lags its trajectory, and adjust offsets the plans.
Outcome lagging_run(const PlannerParams& params, bool hybrid, double slip, std::uint64_t seed) {
  const Task task;
  RampPlanner p(params, RobotModel{}, task, seed, hybrid);
  BodyState s;
  s.pose = Pose{0.0, 0.0, 0.785398};
  REQUIRE(p.start(0.0, s) == Status::ok);
  const double dt = 0.01;
  const std::vector<ObstacleObservation> none;
  Outcome out;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * dt;
    s.t = t;
    if (k % 7 == 0) p.sense(t, none);
    if (k % 5 == 0 && p.plan(t, s) == Status::goal_reached) {
      out.goal_reached = true;
      break;
    }
    if (t >= p.next_control_time() - 1e-9) p.control(t, s);
    const Twist c = p.command(t, s);
    s.v = slip * c.v;
    s.w = c.w;
    s.pose.theta += s.w * dt;
    s.pose.x += s.v * std::cos(s.pose.theta) * dt;
    s.pose.y += s.v * std::sin(s.pose.theta) * dt;
  }
  out.distance = std::hypot(task.goal.x() - s.pose.x, task.goal.y() - s.pose.y);
  return out;
}

}  // namespace

TEST_CASE("a robot that lags its trajectories still drives to the goal: adjust never moves it",
          "[planner][adjust]") {
  for (const char* profile : {"paper", "tuned"}) {
    PlannerParams params;
    apply_profile(*find_profile(profile), params, [](const ParamInfo&) { return false; });
    for (const bool hybrid : {true, false})
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        INFO("profile " << profile << (hybrid ? " hybrid" : " holonomic") << " seed " << seed);
        const Outcome o = lagging_run(params, hybrid, 0.8, seed);
        CHECK(o.goal_reached);
        CHECK(o.distance <= Task{}.goal_tolerance + 0.02);
      }
  }
}
