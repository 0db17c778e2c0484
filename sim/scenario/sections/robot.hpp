#pragma once
// The `robot:` section's tables: the robot, its limits and its motion error.

#include "sim/scenario/key.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/sections/shape.hpp"

namespace ramp::sim::format {

template <>
struct Table<Limits> {
  static constexpr const char* name = "limits";
  static constexpr const char* what = "a map of limits (v, w, a, alpha, min_radius)";
  template <class F>
  static void keys(Limits& l, F&& f) {
    f(Key("v", "m/s", "max linear speed").positive(), l.v);
    f(Key("w", "rad/s", "max angular speed (pi/4)").positive(), l.w);
    f(Key("a", "m/s^2", "max linear acceleration").positive(), l.a);
    f(Key("alpha", "rad/s^2", "max angular acceleration (pi/2)").positive(), l.alpha);
    f(Key("min_radius", "m", "smallest turning radius on a non-holonomic segment").positive(), l.min_radius);
  }
};

template <>
struct Table<MotionError> {
  static constexpr const char* name = "motion_error";
  static constexpr const char* what = "a map of motion errors";
  template <class F>
  static void keys(MotionError& m, F&& f) {
    f(Key("wheel_bias", "", "constant gain of the left and right wheel: achieved = commanded x gain")
          .positive().as("two wheel gains [left, right]").type("`[l, r]`"),
      m.wheel_bias);
    f(Key("wheel_noise", "", "std dev of a relative error of each wheel's achieved speed, redrawn every `period`")
          .non_negative(),
      m.wheel_noise);
    f(Key("period", "s", "time between redraws of the wheel noise").positive(), m.period);
    f(Key("odometry", "m/m, rad/rad",
          "std dev of the odometry's position error per metre travelled and heading error per radian "
          "turned")
          .non_negative().as("two error rates [position per metre, heading per radian]").type("`[p, h]`"),
      m.odometry);
  }
};

template <>
struct Table<RobotSpec> {
  static constexpr const char* name = "robot";
  static constexpr const char* what = "a map of robot settings";
  template <class F>
  static void keys(RobotSpec& r, F&& f) {
    f(Key("shape", "", "footprint"), r.shape);
    f(Key("start", "m, m, rad", "start pose").required(), r.start);
    f(Key("goal", "m, m, (rad)", "`[x, y]`, or `[x, y, theta]` where theta is a soft preference")
          .required().as("a position [x, y] or a pose [x, y, theta]").type("position or pose"),
      Goal{r.goal, r.has_goal_theta, r.goal_theta});
    f(Key("goal_tolerance", "m", "the goal is reached when the body centre is within this distance").positive(),
      r.goal_tolerance);
    f(Key("limits", "", "limits of the robot's drive").documented_inline(), r.limits);
    f(Key("wheel_base", "m", "distance between the drive wheels").positive(), r.wheel_base);
    f(Key("motion_error", "", "with every key at its default the robot moves exactly as commanded (within its "
                              "limits) and odometry equals ground truth")
          .documented_inline(),
      r.motion_error);
  }
};

}  // namespace ramp::sim::format
