// The OMPL baseline's planning (planner/ompl/), in a build with OMPL:
//   BM_OmplSearch/K          one plan from the paper's start (RRTConnect, simplification,
//                            time-parameterisation) with its default budget: K = 0 no
//                            obstacle, 1 a standing one on the line to the goal, 3 three
//                            standing ones around it
//   BM_OmplPlanningCycle/S   planning-cycle compute time in the loop of whole runs of the paper
//                            scenario S (0 one dynamic, 1 two dynamic one static, 2 three dynamic),
//                            seeds 1, 2, ...: most cycles only check, some replan
// Counters as bench_planner.cpp's (mean_us, p50_us, p99_us, max_us, cycles).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench/planning_cycle_counters.hpp"
#include "sim/scenario/scenario_loader.hpp"

#ifdef RAMP_HAVE_OMPL
#include "planner/ompl/dubins_search.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

PredictedObstacle standing(double x, double y) {
  BodyState s;
  s.pose = {x, y, 0.0};
  Footprint f;
  f.circle = true;
  f.radius = 0.25;
  return {f, Prediction(s, PredictionParams{})};
}

void BM_OmplSearch(benchmark::State& st) {
  const OmplParams p;
  RobotModel robot;
  robot.footprint.circle = true;
  robot.footprint.radius = 0.2;
  Task task;
  task.region_margin = 1.0;
  CollisionQuery q;
  q.robot = &robot.footprint;
  q.margin = p.safety_margin;
  q.margin_growth = p.margin_growth;
  q.goal = task.goal;
  q.goal_radius = task.goal_tolerance;
  const double m = task.region_margin - robot.footprint.radius - p.safety_margin - p.edge_clearance;
  q.lo = Vec2(-m, -m);
  q.hi = task.region + Vec2(m, m);
  std::vector<PredictedObstacle> obstacles;
  if (st.range(0) >= 1) obstacles.push_back(standing(1.75, 1.75));
  if (st.range(0) >= 3) obstacles.push_back(standing(1.0, 2.6)), obstacles.push_back(standing(2.6, 1.0));
  DubinsSearch search(p, robot, task, q, 0.1, 1);
  TrajectoryState start;
  start.theta = 0.785398;
  Trajectory out;
  std::vector<Vec2> waypoints;
  double found = 0.0, iterations = 0.0;
  for (auto _ : st) {
    long left = p.iterations;
    SearchStats stats;
    found += search.search(start, obstacles, [&] { return left-- > 0; }, out, waypoints, stats) == SearchStatus::found;
    iterations += static_cast<double>(stats.iterations);
  }
  st.counters["found"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
  st.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

void BM_OmplPlanningCycle(benchmark::State& st) {
  static const char* const files[] = {"paper-one-dynamic", "paper-two-dynamic-one-static", "paper-three-dynamic"};
  const auto loaded = sim::load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/" + files[st.range(0)] +
                                              ".yaml", {"planner.mode=ompl"});
  if (!loaded.scenario) {
    st.SkipWithError("a paper scenario does not load");
    return;
  }
  sim::planning_cycle_counters(st, *loaded.scenario, false);
}

}  // namespace

BENCHMARK(BM_OmplSearch)->Arg(0)->Arg(1)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OmplPlanningCycle)->DenseRange(0, 2)->Iterations(10)->Unit(benchmark::kMillisecond);

#endif  // RAMP_HAVE_OMPL
