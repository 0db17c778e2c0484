#pragma once
// The `hostile:` section's tables: conditions that make the planner's life hard, each off at its
// default (sensing dropouts and latency, noisy obstacle states, obstacles that halt or reverse,
// an odometry jump). The plant applies them (sim/plant.hpp).

#include "sim/scenario/key.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim::format {

constexpr double kMaxLatency = 5.0;  ///< [s]: the obstacles' states the plant keeps for hostile.latency

template <>
struct Table<ObstacleNoise> {
  static constexpr const char* name = "obstacle_noise";
  static constexpr const char* what = "a map of noise std devs (position, heading, speed, turn_rate)";
  template <class F>
  static void keys(ObstacleNoise& n, F&& f) {
    f(Key("position", "m", "std dev of each coordinate of a moving obstacle's received position").between(0.0, 1.0),
      n.position);
    f(Key("heading", "rad", "std dev of its received heading").between(0.0, 3.141593), n.heading);
    f(Key("speed", "m/s", "std dev of its received forward speed").between(0.0, 1.0), n.speed);
    f(Key("turn_rate", "rad/s", "std dev of its received turn rate").between(0.0, 3.141593), n.turn_rate);
  }
};

template <>
struct Table<ObstacleFault> {
  static constexpr const char* name = "obstacle_fault";
  static constexpr const char* what = "a map with rate, time";
  template <class F>
  static void keys(ObstacleFault& o, F&& f) {
    f(Key("rate", "1/s", "expected starts per second of each moving obstacle (its own Poisson process; the next "
                         "can start only after one ends); 0: never")
          .between(0.0, 10.0),
      o.rate);
    f(Key("time", "s", "how long each lasts").between(0.01, 3600.0), o.time);
  }
};

template <>
struct Table<OdometryJump> {
  static constexpr const char* name = "odometry_jump";
  static constexpr const char* what = "a map with at, dx, dy, dtheta";
  template <class F>
  static void keys(OdometryJump& j, F&& f) {
    f(Key("at", "s",
          "when: the odometry of the first physics step ending at or after it is off by (dx, dy, dtheta) from then on")
          .positive().shows("`forever` (never)"),
      TimeOrForever{j.at});
    f(Key("dx", "m", "the jump along the world's x").between(-10.0, 10.0), j.dx);
    f(Key("dy", "m", "the jump along the world's y").between(-10.0, 10.0), j.dy);
    f(Key("dtheta", "rad", "the jump of the heading; the motion seen after it is turned by as much")
          .between(-3.141593, 3.141593),
      j.dtheta);
  }
};

template <>
struct Table<HostileSpec> {
  static constexpr const char* name = "hostile";
  static constexpr const char* what = "a map of hostile conditions";
  template <class F>
  static void keys(HostileSpec& h, F&& f) {
    f(Key("dropout", "", "probability that a sensing cycle after t = 0 is lost: the planner is not called with "
                         "obstacles that cycle and keeps what it sensed before")
          .between(0.0, 1.0),
      h.dropout);
    f(Key("latency", "s", "age of the obstacles' states the planner receives, stamped with the time they were "
                          "measured (the physics step at or before t - latency)")
          .between(0.0, kMaxLatency),
      h.latency);
    f(Key("noise", "", "Gaussian noise on each moving obstacle's received state, redrawn every sensing cycle; "
                       "ground truth is unchanged")
          .documented_inline(),
      h.noise);
    f(Key("halts", "", "moving obstacles stop dead for `time` (their drive commanded to zero, within its "
                       "acceleration limits); the script's clock runs on")
          .documented_inline(),
      h.halts);
    f(Key("reversals", "", "moving obstacles drive their script's command backwards (-v, -w) for `time`; a halt "
                           "at the same time wins")
          .documented_inline(),
      h.reversals);
    f(Key("odometry_jump", "", "a kidnapped-robot step of the odometry the planner sees (not of the robot)")
          .documented_inline(),
      h.odometry_jump);
  }
};

}  // namespace ramp::sim::format
