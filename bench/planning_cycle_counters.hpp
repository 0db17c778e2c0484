#pragma once
// The planning-cycle counters of the benchmarks that run whole scenarios (bench_planner.cpp,
// bench_ompl.cpp): the executive's steady-clock measurement around each planner.plan() call.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "sim/executive.hpp"

namespace ramp::sim {

/// Runs `sc` once per iteration (seeds 1, 2, ...) and sets the planning-cycle counters: the
/// mean over all cycles, the median run's p50, the p99 of the worst run (`worst_p99`) or of the
/// median run, the largest cycle, and the number of cycles.
inline void planning_cycle_counters(benchmark::State& st, Scenario sc, bool worst_p99) {
  std::vector<double> p50, p99, mx;
  double cycles = 0.0, weighted = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    sc.seed = seed++;
    const RunResult r = run_scenario(sc);
    const Moments& m = r.summary.planning_cycle_ms;
    p50.push_back(m.p50);
    p99.push_back(m.p99);
    mx.push_back(m.max);
    weighted += m.mean * static_cast<double>(m.n);
    cycles += static_cast<double>(m.n);
  }
  std::sort(p50.begin(), p50.end());
  std::sort(p99.begin(), p99.end());
  st.counters["mean_us"] = cycles > 0 ? 1e3 * weighted / cycles : 0.0;
  st.counters["p50_us"] = 1e3 * p50[p50.size() / 2];
  st.counters["p99_us"] = 1e3 * (worst_p99 ? p99.back() : p99[p99.size() / 2]);
  st.counters["max_us"] = 1e3 * *std::max_element(mx.begin(), mx.end());
  st.counters["cycles"] = cycles;
}

}  // namespace ramp::sim
