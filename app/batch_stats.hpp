#pragma once
// Statistics of a batch per scenario and mode: outcome counts and rates over all runs;
// sample statistics with 95% confidence intervals of the mean (Student's t) over the runs
// that reached the goal; cycle times pooled over every cycle of those runs.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "app/batch_results.hpp"

namespace ramp::app {

struct SampleStats {
  std::size_t n{0};
  double mean{0}, sd{0};     ///< sd: sample standard deviation (n - 1)
  double ci_lo{0}, ci_hi{0}; ///< 95% confidence interval of the mean; equal to the mean for n < 2
  double min{0}, p50{0}, max{0};
};

SampleStats sample_stats(const std::vector<double>& values);

/// A proportion k / n with its 95% confidence interval (Wilson's score interval).
struct Proportion {
  std::size_t k{0}, n{0};
  double p{0}, ci_lo{0}, ci_hi{0};
};
Proportion proportion(std::size_t k, std::size_t n);

/// Seeds run in both groups and reaching the goal in both: the mean difference of time to goal
/// (b - a) with its 95% confidence interval (Student's t over the paired differences).
SampleStats paired_time_difference(const std::vector<std::pair<std::uint64_t, double>>& a,
                                   const std::vector<std::pair<std::uint64_t, double>>& b);

/// Per-run moments of one run's cycles: count, mean, sample sd, largest value.
struct CycleMoments {
  std::size_t n{0};
  double mean{0}, sd{0}, max{0};
};

/// Moments of all cycles of many runs, from each run's moments: mean over every cycle and
/// the sample sd of all cycles, sqrt([sum (n_i - 1) s_i^2 + sum n_i (m_i - M)^2] / (N - 1)).
CycleMoments pool(const std::vector<CycleMoments>& runs);

/// A per-run value that the batch summarises.
struct Metric {
  const char* key;    ///< summary.json field (flattened)
  const char* label;  ///< for tables.md
  const char* unit;   ///< "" for counts
  int decimals;       ///< in tables.md
};

/// The metrics of summary.json's statistics, in table order.
const std::vector<Metric>& batch_metrics();

/// Outcomes in the order they are counted: goal, collision, timeout, fault, error, hung, crashed.
const std::vector<std::string>& outcome_names();

struct GroupStats {
  std::string scenario, mode;
  std::size_t runs{0};
  std::vector<std::pair<std::string, std::size_t>> outcomes;  ///< outcome_names() order
  std::vector<std::pair<std::string, SampleStats>> metrics;   ///< batch_metrics() order, over goal runs
  CycleMoments planning_cycle_ms;  ///< compute time of a planning cycle [ms], all cycles of goal runs
  CycleMoments control_cycle_s;    ///< control cycle length [s], all cycles of goal runs
  std::vector<std::pair<std::uint64_t, double>> goal_times;  ///< (seed, time to goal [s]) of goal runs, by seed
  /// Planning-cycle compute time over all runs that have one [ms]: the median of the runs' own
  /// medians, the median of their 99th percentiles, the largest cycle of any run.
  double planning_p50{0}, planning_p99{0}, planning_max{0};
  std::size_t planning_runs{0};
  /// Runs without the goal by summary.json's failure_cause (sim::failure_causes() order, then
  /// any other cause; a run that left no summary: its outcome).
  std::vector<std::pair<std::string, std::size_t>> causes;
  /// Collisions on seeds where the oracle found a collision-free trajectory (batches with the
  /// mode `oracle`, app/oracle_fields.hpp), and those not shown avoidable.
  std::size_t avoidable_collisions{0}, unshown_collisions{0};

  std::size_t count(const std::string& outcome) const;
  double rate(const std::string& outcome) const;  ///< count / runs, 0 without runs
  const SampleStats& metric(const std::string& key) const;
};

/// One group per scenario and mode of the batch, batch order, even if it holds no runs.
std::vector<GroupStats> group_stats(const BatchInfo& info, const std::vector<RunRecord>& records);

Json to_json(const GroupStats& g);

}  // namespace ramp::app
