// Benchmarks of the trajectory generator over pre-generated seeded random inputs.
//   BM_MotionProfile1D            one time-optimal 1-DOF profile (target: mean <= 100 ns)
//   BM_HybridConvert              5-knot path -> hybrid trajectory with samples, heading matched (target <= 10 us)
//   BM_HybridConvertAnyHeading    the same from random headings (transition search and fallbacks)
//   BM_HybridConvertAnyHeadingArcs  the same with arc_turns (profile tuned): arcs, not turns in place
//   BM_BuildTransition            switch search of Sec. III-B, m = 5, with samples
// Each reports the mean per call and, as the counter worst_ns, the slowest single input in CPU
// time (each input timed alone, best of 3 runs of a batch, so the machine's noise is not counted).
// On a shared machine compare the CPU column: the wall-clock Time includes other processes.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <vector>

#include "planner/motion_profile.hpp"
#include "planner/rng.hpp"
#include "planner/trajectory_builder.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

/// This thread's CPU time [ns]: unlike the wall clock, not inflated when the machine is shared.
double thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

/// Slowest input: per-call CPU ns of the slowest input, each timed over `reps` calls, best of 3.
template <class F>
double worst_input_ns(std::size_t n, int reps, F&& run) {
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double best = 1e300;
    for (int trial = 0; trial < 3; ++trial) {
      const double t0 = thread_cpu_ns();
      for (int r = 0; r < reps; ++r) run(i);
      best = std::min(best, (thread_cpu_ns() - t0) / reps);
    }
    worst = std::max(worst, best);
  }
  return worst;
}

std::vector<ProfileInput> profile_inputs() {
  Rng rng(1);
  std::vector<ProfileInput> v(4096);
  for (ProfileInput& in : v) {
    in.vmax = rng.uniform(0.05, 5.0);
    in.amax = rng.uniform(0.05, 5.0);
    in.p0 = rng.uniform(-5.0, 5.0);
    in.pt = rng.uniform(-5.0, 5.0);
    in.v0 = rng.uniform(-1.2, 1.2) * in.vmax;
    in.vt = rng.uniform(-1.0, 1.0) * in.vmax;
  }
  return v;
}

Path random_path(Rng& rng, const Vec2& start, int knots) {
  Path p;
  p.knots.push_back(start);
  while (static_cast<int>(p.knots.size()) < knots) {
    const Vec2 k(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    if ((k - p.knots.back()).norm() >= 0.33) p.knots.push_back(k);
  }
  return p;
}

struct ConvertCase {
  Path path;
  TrajectoryState start;
};

std::vector<ConvertCase> convert_cases(bool matched) {
  Rng rng(matched ? 2 : 3);
  std::vector<ConvertCase> v(256);
  for (ConvertCase& c : v) {
    const Vec2 s(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    c.path = random_path(rng, s, 5);
    c.start.x = s.x();
    c.start.y = s.y();
    c.start.theta = matched ? c.path.segment_heading(0) : rng.uniform(-kPi, kPi);
    c.start.v = rng.uniform(0.0, 0.33);
  }
  return v;
}

void BM_MotionProfile1D(benchmark::State& state) {
  const std::vector<ProfileInput> in = profile_inputs();
  Profile1D out;
  std::size_t i = 0;
  for (auto _ : state) {
    compute_profile(in[i], out);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & (in.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["worst_ns"] = worst_input_ns(in.size(), 256, [&](std::size_t k) {
    compute_profile(in[k], out);
    benchmark::DoNotOptimize(out);
  });
}

void convert_bench(benchmark::State& state, bool matched, bool arc_turns = false) {
  const std::vector<ConvertCase> cases = convert_cases(matched);
  const Limits lim;
  TrajectoryParams prm;
  prm.arc_turns = arc_turns;
  Trajectory out;
  std::size_t i = 0;
  for (auto _ : state) {
    build_hybrid(cases[i].path, cases[i].start, lim, prm, out);
    benchmark::DoNotOptimize(out.samples().data());
    i = (i + 1) % cases.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["worst_ns"] = worst_input_ns(cases.size(), 16, [&](std::size_t k) {
    build_hybrid(cases[k].path, cases[k].start, lim, prm, out);
    benchmark::DoNotOptimize(out.samples().data());
  });
}

void BM_HybridConvert(benchmark::State& state) { convert_bench(state, true); }
void BM_HybridConvertAnyHeading(benchmark::State& state) { convert_bench(state, false); }
void BM_HybridConvertAnyHeadingArcs(benchmark::State& state) { convert_bench(state, false, true); }

struct SwitchCase {
  Trajectory current;
  Path target;
  double t_from{0.0}, t_to{0.0};
};

std::vector<SwitchCase> switch_cases() {
  Rng rng(4);
  const Limits lim;
  const TrajectoryParams prm;
  std::vector<SwitchCase> v;
  while (v.size() < 128) {
    SwitchCase c;
    const Vec2 s(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    const Path p = random_path(rng, s, 5);
    TrajectoryState s0;
    s0.x = s.x();
    s0.y = s.y();
    s0.theta = p.segment_heading(0);
    if (build_hybrid(p, s0, lim, prm, c.current) != BuildStatus::ok) continue;
    c.t_from = rng.uniform(0.0, 0.3) * c.current.duration();
    c.t_to = c.t_from + rng.uniform(1.2, 1.6);
    c.target = random_path(rng, c.current.state_at(c.t_to).position(), 5);
    v.push_back(std::move(c));
  }
  return v;
}

void BM_BuildTransition(benchmark::State& state) {
  const std::vector<SwitchCase> cases = switch_cases();
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory out;
  double t_switch = 0.0;
  std::size_t i = 0, switched = 0;
  for (auto _ : state) {
    const SwitchCase& c = cases[i];
    switched += build_transition(c.current, c.t_from, c.t_to, prm.transition_m, c.target, lim, prm, out, t_switch) ==
                BuildStatus::ok;
    benchmark::DoNotOptimize(out.samples().data());
    i = (i + 1) % cases.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["switched_fraction"] = static_cast<double>(switched) / static_cast<double>(state.iterations());
  state.counters["worst_ns"] = worst_input_ns(cases.size(), 16, [&](std::size_t k) {
    const SwitchCase& c = cases[k];
    build_transition(c.current, c.t_from, c.t_to, prm.transition_m, c.target, lim, prm, out, t_switch);
    benchmark::DoNotOptimize(out.samples().data());
  });
}

}  // namespace

BENCHMARK(BM_MotionProfile1D);
BENCHMARK(BM_HybridConvert);
BENCHMARK(BM_HybridConvertAnyHeading);
BENCHMARK(BM_HybridConvertAnyHeadingArcs);
BENCHMARK(BM_BuildTransition);
