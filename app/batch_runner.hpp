#pragma once
// Executing a batch's runs on J workers, each run isolated so that one that fails, hangs or
// crashes is recorded with its outcome and the others go on.
//
// Isolation `process` (the default): a pool of J worker processes forked from the batch
// (fork without exec: a worker shares the parent's loaded code and scenarios). The parent
// sends each idle worker the index of a run over a pipe and reads back the run's row and
// path; it starts no threads, so forking is safe. A worker that crashes is reaped and its run
// recorded as `crashed`; one that outlives its run's wall-clock budget is killed and its run
// recorded as `hung`; a fresh worker replaces either. Costs measured on the 2-core test
// machine: ~0.7 ms per run, against ~12 ms of CPU for a fork per run (the parent had ~1300
// mappings to copy) and ~0.4 s of CPU to exec `ramp` per run when it linked OpenCV (~250
// shared libraries; ~7 ms since the renderer is a plugin), while a run of the paper's
// scenario takes ~25 ms.
// Isolation `thread`: runs in worker threads of this process, no per-run cost, but a crash
// ends the batch and a hang is seen only between physics steps.
//
// Test hook: the environment variable RAMP_BATCH_FAULT="KIND@SEED[,KIND@SEED...]", KIND one of
// error (throws), crash (SIGSEGV), hang (never returns), makes the runs of those seeds fail
// after their first physics step.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "app/summary_json.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::app {

enum class Isolation { process, thread };

/// Outcomes of a run beyond summary.json's goal, collision and timeout.
inline constexpr const char* kOutcomeError = "error";      ///< the run threw or exited with an error
inline constexpr const char* kOutcomeHung = "hung";        ///< killed after its wall-clock budget
inline constexpr const char* kOutcomeCrashed = "crashed";  ///< ended by a signal

/// One run to execute: a loaded scenario (its planner.mode set) and the seed to give it.
struct RunJob {
  const sim::Scenario* scenario{nullptr};
  std::uint64_t seed{1};
};

/// What a run left: its row (summary.json's fields plus "failure": "" or why it failed) and
/// the robot's ground-truth path {"dt": [s], "x": [m], "y": [m]} sampled every kPathPeriod.
struct RunOutput {
  Json row;
  Json path;
};

inline constexpr double kPathPeriod = 0.2;  ///< path sample period [s]

/// Smallest default wall-clock budget of a run [s]: short test scenarios still get time to start.
inline constexpr double kMinDefaultBudget = 10.0;

/// What the execution cost, beside the runs' own outputs.
struct RunnerStats {
  std::size_t workers_started{0};  ///< worker processes forked (replacements included); 0 with threads
  long max_rss_kb{0};              ///< largest resident memory of a worker process (of this process with threads) [KiB]
};

struct RunnerOptions {
  int jobs{1};
  Isolation isolation{Isolation::process};
  double budget_s{0.0};  ///< wall-clock budget of a run [s]; <= 0: the scenario's duration, at least kMinDefaultBudget
  /// Called on the calling thread when a run ends and at least every 0.25 s: (done, total).
  std::function<void(std::size_t, std::size_t)> on_progress;
};

/// The row of a run that left no summary: every field null but scenario, seed, mode, outcome.
Json failed_row(const sim::Scenario& scenario, std::uint64_t seed, const std::string& outcome,
                const std::string& why);

/// Parse RAMP_BATCH_FAULT; throws std::invalid_argument naming the problem.
void check_fault_environment();

/// Execute every job; outputs in job order.
/// Execute every job; outputs in job order. `stats`, when given, receives what it cost.
std::vector<RunOutput> execute_runs(const std::vector<RunJob>& jobs, const RunnerOptions& options,
                                    RunnerStats* stats = nullptr);

}  // namespace ramp::app
