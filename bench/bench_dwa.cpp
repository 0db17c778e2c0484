// Planning-cycle compute time of the `dwa` planner: one plan() per iteration (the executive
// times exactly this call), the window searched from a robot driving at 0.3 m/s.
//   BM_DwaPlanningCycle/3    the obstacles of scenarios/paper-three-dynamic.yaml at their start
//                            poses, driving at 0.3 m/s as in their straight starts
//   BM_DwaPlanningCycle/50   fifty obstacles on a grid 1.2 m apart in a 9.6 m square, moving
//                            on arcs (S-like legs), every tenth standing (the navigation
//                            function around them is built once, in the first cycle)
// The robot moves on by the command between cycles (20 Hz), so each cycle searches a new window.
// Counters: p50_us, p99_us and max_us of the plan() calls (wall clock: on a loaded machine the
// 99th percentile is mostly preemption), and the most pairs rolled out in a cycle.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "planner/dwa/arc_rollout.hpp"
#include "planner/dwa/dwa_planner.hpp"
#include "sim/planner_setup.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

struct Setup {
  PlannerSetup planner;
  BodyState robot;
  std::vector<ObstacleObservation> obstacles;
};

/// The paper's scene: the robot and obstacles of scenarios/paper-three-dynamic.yaml.
bool paper_setup(Setup& s) {
  const auto loaded = sim::load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/paper-three-dynamic.yaml");
  if (!loaded.scenario) return false;
  const sim::Scenario& sc = *loaded.scenario;
  s.planner = sim::planner_setup(sc);
  s.robot.pose = sc.robot.start;
  s.robot.v = 0.3;
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
    ObstacleObservation o;
    o.id = static_cast<int>(i);
    o.state.pose = sc.obstacles[i].start;
    o.state.v = 0.3;
    o.footprint = sc.obstacles[i].shape.footprint();
    s.obstacles.push_back(o);
  }
  return true;
}

/// Fifty obstacles on a 1.2 m grid in a 9.6 m square; the robot between them.
void crowd_setup(Setup& s) {
  s.planner.params.mode = "dwa";
  s.planner.robot.footprint.radius = 0.2;
  s.planner.robot.footprint.circle = true;
  s.planner.task.region = Vec2(9.6, 9.6);
  s.planner.task.goal = Vec2(9.6, 9.6);
  s.planner.task.region_margin = 1.0;
  s.robot.pose = {4.2, 4.2, 0.785398};
  s.robot.v = 0.3;
  for (int i = 0; i < 50; ++i) {
    ObstacleObservation o;
    o.id = i;
    o.state.pose = {1.2 * (1 + i % 7), 1.2 * (1 + i / 7), 0.7 * i};
    o.state.v = i % 10 == 0 ? 0.0 : 0.3;
    o.state.w = i % 2 == 0 ? 0.7 : -0.7;
    o.footprint.radius = 0.2;
    o.footprint.circle = true;
    s.obstacles.push_back(o);
  }
}

void BM_DwaPlanningCycle(benchmark::State& st) {
  Setup s;
  if (st.range(0) == 3) {
    if (!paper_setup(s)) {
      st.SkipWithError("scenarios/paper-three-dynamic.yaml does not load");
      return;
    }
  } else {
    crowd_setup(s);
  }
  s.planner.params.mode = "dwa";
  auto make = [&] {
    auto p = std::make_unique<DwaPlanner>(s.planner.params, s.planner.robot, s.planner.task);
    p->sense(0.0, s.obstacles);
    p->start(0.0, s.robot);
    return p;
  };
  std::unique_ptr<DwaPlanner> p = make();
  std::vector<double> us;
  BodyState robot = s.robot;
  double t = 0.0;
  std::size_t pairs = 0;
  for (auto _ : st) {
    const auto c0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(p->plan(t, robot));
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count());
    pairs = std::max(pairs, p->candidates().size());
    // on to the next cycle: 0.05 s at the command; back to the start every 4 s (the predictions
    // stay those of t = 0)
    const Twist c = p->command(t, robot);
    robot.pose = arc_pose(robot.pose, c, 0.05);
    robot.v = c.v;
    robot.w = c.w;
    t += 0.05;
    robot.t = t;
    if (t > 4.0 || p->goal_reached()) {
      p = make();
      robot = s.robot;
      t = 0.0;
    }
  }
  std::sort(us.begin(), us.end());
  st.counters["p50_us"] = us[us.size() / 2];
  st.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  st.counters["max_us"] = us.back();
  st.counters["pairs"] = static_cast<double>(pairs);
}

}  // namespace

BENCHMARK(BM_DwaPlanningCycle)->Arg(3)->Arg(50)->ArgName("obstacles")->Unit(benchmark::kMicrosecond);
