// Planning-cycle compute time in the loop (the executive's steady-clock measurement around
// each planner.plan() call), over population sizes and obstacle counts.
//   BM_PlanningCycle/P/N     population P, N obstacles in S-like motion in a square that grows
//                            with N; one whole run per iteration, seeds 1, 2, ...
//   BM_PlanningCyclePaper    scenarios/paper-three-dynamic.yaml (population 3, three obstacles)
// Counters: mean_us, p50_us, p99_us and max_us of the planning cycles of all runs, cycles.
// Targets (issue 4): p50 <= 100 us and p99 <= 500 us for population 3 with three obstacles.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/executive.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;
using namespace ramp::sim;

namespace {

ScriptStep s_motion() {
  ScriptStep s;
  s.kind = ScriptStep::Kind::s_motion;
  s.time = 60.0;
  s.speed_range = {0.28, 0.33};
  s.rate_range = {0.64, 0.8};
  s.switch_range = {2.0, 3.0};
  return s;
}

/// The robot crosses a square of side L from corner to corner; N obstacles start on a grid
/// inside it (1.2 m apart, off the diagonal's ends) and move S-like.
Scenario grid_scenario(int population, int n) {
  Scenario sc;
  sc.name = "bench";
  sc.duration = 40.0;
  const int per_row = std::max(2, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  const double L = std::max(3.5, 1.2 * (per_row + 1));
  sc.world.size = {L, L};
  sc.robot.start = {0.0, 0.0, 0.785398};
  sc.robot.goal = Vec2(L, L);
  sc.planner.population = population;
  for (int i = 0; i < n; ++i) {
    ObstacleSpec o;
    o.name = "ob" + std::to_string(i);
    o.start = {1.2 * (1 + i % per_row), 1.2 * (1 + i / per_row), 0.7 * i};
    o.script = {s_motion()};
    sc.obstacles.push_back(o);
  }
  return sc;
}

/// Runs `sc` once per iteration (seeds 1, 2, ...) and sets the planning-cycle counters: the
/// mean over all cycles, the median run's p50, the p99 of the worst run (`worst_p99`) or of the
/// median run, the largest cycle, and the number of cycles.
void planning_cycle_counters(benchmark::State& st, Scenario sc, bool worst_p99) {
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

void BM_PlanningCycle(benchmark::State& st) {
  planning_cycle_counters(st, grid_scenario(static_cast<int>(st.range(0)), static_cast<int>(st.range(1))), true);
}

void BM_PlanningCyclePaper(benchmark::State& st) {
  const auto loaded = load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/paper-three-dynamic.yaml");
  if (!loaded.scenario) {
    st.SkipWithError("scenarios/paper-three-dynamic.yaml does not load");
    return;
  }
  planning_cycle_counters(st, *loaded.scenario, false);
}

}  // namespace

BENCHMARK(BM_PlanningCycle)
    ->ArgsProduct({{3, 8, 32, 128}, {1, 3, 10, 50}})
    ->ArgNames({"population", "obstacles"})
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanningCyclePaper)->Iterations(20)->Unit(benchmark::kMillisecond);
