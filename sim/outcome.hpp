#pragma once
// How a run ended. summary.json writes it as its string (../CLI.md): the names never change,
// new outcomes may be added.

#include <string>

namespace ramp::sim {

enum class Outcome {
  goal,       ///< the robot's centre came within the goal tolerance (ground truth)
  collision,  ///< the robot touched another body
  timeout,    ///< the scenario's duration passed (or the run was stopped)
  fault,      ///< the planner refused its input (invalid_input): the run ends there
  /// The planner declared the goal (from its odometry) and the robot came to rest with its
  /// centre outside the goal tolerance (ground truth).
  stopped_short,
};

const char* to_string(Outcome o);

}  // namespace ramp::sim
