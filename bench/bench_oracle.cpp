// The oracle's search (planner/oracle/oracle_search.hpp) per seed: one search per iteration,
// seeds 1, 2, ..., from the robot's start against the obstacles' future recorded for that seed
// (the recording is not timed).
//   BM_OracleSearchPaper    scenarios/paper-three-dynamic.yaml
//   BM_OracleSearchPaperOne scenarios/paper-one-dynamic.yaml
//   BM_OracleSearchPaperTwo scenarios/paper-two-dynamic-one-static.yaml
// Seeds: 1..RAMP_ORACLE_BENCH_SEEDS (default 100); RAMP_ORACLE_BENCH_VERBOSE=1 prints a line
// per seed (time, nodes expanded, status, planned time); RAMP_ORACLE_BENCH_SET=KEY=VALUE,...
// sets keys of the `oracle:` block (e.g. primitive_time=0.4,heading_bins=32).
// Counters: p50_s, max_s, mean_s of the search's CPU time (one core, however loaded the
// machine); nodes_p50, nodes_max (expanded);
// found, none, budget (seeds of each status); worst_seed; mean_planned_s (seeds found).
// Target (issue 12): at most 5 s per seed on one core on the paper scenario.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <type_traits>
#include <vector>

#include "planner/oracle/oracle_search.hpp"
#include "sim/obstacle_future_recorder.hpp"
#include "sim/planner_setup.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;
using namespace ramp::sim;

namespace {

/// CPU time of this thread [s]: the search's cost on one core, whatever else runs on the machine.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// RAMP_ORACLE_BENCH_SET=KEY=VALUE,...: keys of the `oracle:` block, for tuning.
bool set_params(planner::OracleParams& p) {
  const char* env = std::getenv("RAMP_ORACLE_BENCH_SET");
  if (!env) return true;
  std::string s = env;
  for (std::size_t at = 0; at < s.size();) {
    const std::size_t end = std::min(s.find(',', at), s.size());
    const std::string item = s.substr(at, end - at);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) return false;
    bool known = false;
    const double value = std::atof(item.substr(eq + 1).c_str());
    planner::for_each_param(p, [&](const planner::ParamInfo& info, auto& field) {
      if (item.compare(0, eq, info.key) != 0 || std::string(info.key).size() != eq) return;
      field = static_cast<std::remove_reference_t<decltype(field)>>(value);
      known = true;
    });
    if (!known) return false;
    at = end + 1;
  }
  return true;
}

int seeds_from_env() {
  const char* s = std::getenv("RAMP_ORACLE_BENCH_SEEDS");
  return s && std::atoi(s) > 0 ? std::atoi(s) : 100;
}

void search_counters(benchmark::State& st, const std::string& file) {
  const auto loaded = load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/" + file);
  if (!loaded.scenario) {
    st.SkipWithError((file + " does not load").c_str());
    return;
  }
  Scenario sc = *loaded.scenario;
  sc.planner.mode = "oracle";
  if (!set_params(sc.planner.oracle)) {
    st.SkipWithError("RAMP_ORACLE_BENCH_SET: expected KEY=VALUE,... with keys of the oracle block");
    return;
  }
  const bool verbose = std::getenv("RAMP_ORACLE_BENCH_VERBOSE") != nullptr;
  std::vector<double> secs, nodes;
  double found = 0, none = 0, budget = 0, planned = 0, worst = 0, worst_s = -1.0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    st.PauseTiming();
    sc.seed = seed;
    const planner::PlannerSetup setup = planner_setup(sc);
    BodyState start;
    start.pose = sc.robot.start;
    st.ResumeTiming();
    const double c0 = thread_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const planner::OracleResult r = planner::oracle_search(*setup.future, setup.robot, setup.task, start,
                                                           sc.planner.oracle);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double s = thread_cpu_seconds() - c0;
    st.PauseTiming();
    secs.push_back(s);
    nodes.push_back(static_cast<double>(r.expanded));
    found += r.status == planner::OracleStatus::found;
    none += r.status == planner::OracleStatus::none;
    budget += r.status == planner::OracleStatus::budget;
    if (r.status == planner::OracleStatus::found) planned += r.time_to_goal;
    if (s > worst_s) worst_s = s, worst = static_cast<double>(seed);
    if (verbose)
      std::fprintf(stderr, "%s seed %3llu: %7.3f s cpu (%7.3f s wall), %8lld nodes expanded, %s, planned %.2f s\n",
                   sc.name.c_str(), static_cast<unsigned long long>(seed), s, wall,
                   static_cast<long long>(r.expanded), planner::to_string(r.status), r.time_to_goal);
    ++seed;
    st.ResumeTiming();
  }
  std::vector<double> sorted = secs;
  std::sort(sorted.begin(), sorted.end());
  std::sort(nodes.begin(), nodes.end());
  double sum = 0;
  for (double x : secs) sum += x;
  st.counters["p50_s"] = sorted[sorted.size() / 2];
  st.counters["max_s"] = sorted.back();
  st.counters["mean_s"] = sum / sorted.size();
  st.counters["nodes_p50"] = nodes[nodes.size() / 2];
  st.counters["nodes_max"] = nodes.back();
  st.counters["found"] = found;
  st.counters["none"] = none;
  st.counters["budget"] = budget;
  st.counters["worst_seed"] = worst;
  st.counters["mean_planned_s"] = found > 0 ? planned / found : 0.0;
}

void BM_OracleSearchPaper(benchmark::State& st) { search_counters(st, "scenarios/paper-three-dynamic.yaml"); }
void BM_OracleSearchPaperOne(benchmark::State& st) { search_counters(st, "scenarios/paper-one-dynamic.yaml"); }
void BM_OracleSearchPaperTwo(benchmark::State& st) {
  search_counters(st, "scenarios/paper-two-dynamic-one-static.yaml");
}

}  // namespace

BENCHMARK(BM_OracleSearchPaper)->Iterations(seeds_from_env())->Unit(benchmark::kSecond);
BENCHMARK(BM_OracleSearchPaperOne)->Iterations(seeds_from_env())->Unit(benchmark::kSecond);
BENCHMARK(BM_OracleSearchPaperTwo)->Iterations(seeds_from_env())->Unit(benchmark::kSecond);
