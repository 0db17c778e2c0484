#pragma once
// The deterministic executive: the sim clock, the fixed physics step, and the cycles of
// DESIGN.md in a fixed order within a step. Sensing, planning and control cycles each fall
// at the first physics step at or after their time. Planning takes no sim time; its compute
// time is measured with a steady clock and reported, never fed back into the run.
// With `realtime`, the run is paced by the wall clock and planning cycles run back to back
// in their own thread, as on a real base (not deterministic). The world is the plant's
// (sim/plant.hpp), the planner the registry's by planner.mode; a planner call that returns
// invalid_input ends the run as `fault`.

#include <functional>

#include "sim/recorder.hpp"
#include "sim/run_summary.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

struct RunOptions {
  bool record_planner{false};   ///< store planner snapshots in the recording (for video)
  bool realtime{false};         ///< pace to the wall clock, planner in its own thread
  /// Called after every physics step with the sim time; return false to abort the run
  /// (the outcome is then `timeout`). Optional.
  std::function<bool(double)> on_step;
};

struct RunResult {
  RunSummary summary;
  Recording recording;
};

/// Run one scenario from start to goal, collision or timeout.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace ramp::sim
