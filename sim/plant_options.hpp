#pragma once
// How a plant departs from its scenario: for a clairvoyant planner (the oracle), whose runs
// are replays of a plan, and for recording the obstacles' future without the robot.

namespace ramp::sim {

struct PlantOptions {
  /// false: the robot's body is left out of the world (disabled: no contacts, never moves);
  /// body indices are kept, so the obstacles move as they would around a robot touching none.
  bool robot_body{true};
  /// false: the robot's wheels and odometry are exact (the scenario's motion_error reset).
  bool motion_error{true};
};

}  // namespace ramp::sim
