#pragma once
// Halts and reversals of a moving obstacle (hostile.halts, hostile.reversals): each its own
// Poisson process of events of a fixed length, drawn from the run's seed on a stream of its own
// per obstacle, so turning one on changes no other draw. A halt commands the obstacle's drive
// to zero, a reversal drives its script's command backwards; its drive reaches either within
// its own limits. The script runs on underneath.

#include <cstddef>
#include <cstdint>

#include "planner/rng.hpp"
#include "planner/types.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

class ObstacleDisruption {
 public:
  enum class State { none, halted, reversing };

  /// `index`: the obstacle's position in the scenario's list; a static obstacle is never disrupted.
  ObstacleDisruption(const HostileSpec& hostile, std::uint64_t seed, std::size_t index, bool is_static);

  /// What happens to the obstacle at time t (t never decreasing from call to call).
  State state(double t);

 private:
  /// Events of one kind: the current or next one is [start, end).
  struct Process {
    Process(const ObstacleFault& f, Rng rng);
    bool active(double t);
    double rate, length;
    Rng rng;
    double start, end;
  };
  Process halts_, reversals_;
};

/// An obstacle's command in `state` from its script's command `script`.
Twist apply(ObstacleDisruption::State state, const Twist& script);

}  // namespace ramp::sim
