// `ramp sim-ros SCENARIO.yaml [--out DIR]`: the Box2D world as a ROS base, paced by the wall
// clock (bridge/ros_sim.hpp), for trying `ramp bridge` before a real base; writes summary.json
// as `ramp run` does. Exists without ROS too, and then says so (exit 2).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/summary_json.hpp"
#include "sim/scenario/scenario_loader.hpp"

#ifdef RAMP_HAVE_ROS
#include "bridge/ros_sim.hpp"
#include "bridge/signal_watch.hpp"
#endif

namespace fs = std::filesystem;

namespace ramp::app {

namespace {

struct SimRosArgs {
  std::string scenario;
  std::vector<std::string> sets;
  long long seed{-1};
  std::string out;
  bool quiet{false};
};

int sim_ros(const SimRosArgs& a) {
#ifndef RAMP_HAVE_ROS
  (void)a;
  std::fprintf(stderr,
               "ramp sim-ros: this ramp was built without ROS 1 (it needs roscpp, geometry_msgs and nav_msgs; "
               "install them, e.g. with scripts/setup.sh, and configure with -DRAMP_WITH_ROS=ON)\n");
  return kExitBadInput;
#else
  std::vector<std::string> overrides = a.sets;
  if (a.seed >= 0) overrides.push_back("seed=" + std::to_string(a.seed));
  const auto loaded = sim::load_scenario_file(resolve_scenario_path(a.scenario), overrides);
  for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
  if (!loaded.errors.empty()) return kExitBadInput;
  const sim::Scenario& sc = *loaded.scenario;
  const std::string out = !a.out.empty() ? a.out
                                         : (fs::path("results") / "runs" /
                                            (sc.name + "-sim-ros-" + std::to_string(sc.seed)))
                                               .string();
  if (fs::exists(out) && !fs::is_directory(out)) {
    std::fprintf(stderr, "ramp sim-ros: --out %s: exists and is not a folder\n", out.c_str());
    return kExitBadInput;
  }

  bridge::StopFlag stop;
  // Before any other thread starts: SIGINT and SIGTERM end the run as a timeout.
  bridge::SignalWatch signals([&](int sig) { stop.request(sig == SIGINT ? "SIGINT" : "SIGTERM"); });
  const bridge::Say say = [&](const std::string& s) {
    if (!a.quiet) std::fprintf(stderr, "%s\n", s.c_str());
  };
  sim::RunSummary s;
  try {
    s = bridge::run_sim_ros(sc, stop, say);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "ramp sim-ros: %s\n", e.what());
    return stop.requested() ? kExitNoGoal : kExitInternal;
  }
  if (stop.requested()) say("sim-ros: stopped (" + stop.why() + "): the run ends as a timeout");
  make_dirs(out);
  write_file_atomic((fs::path(out) / "summary.json").string(), summary_to_json(s).dump(2) + "\n");
  if (!a.quiet) {
    char when[64];
    if (s.time_to_goal) std::snprintf(when, sizeof when, "goal in %.2f s", *s.time_to_goal);
    else std::snprintf(when, sizeof when, "%s at %.2f s", s.outcome.c_str(), s.sim_time);
    std::printf("%s sim-ros seed %llu: %s, path %.2f m, %d collisions, min clearance %.3f m, %.2fx real time -> %s\n",
                s.scenario.c_str(), static_cast<unsigned long long>(s.seed), when, s.path_length, s.collisions,
                s.min_clearance, s.realtime_factor, out.c_str());
  }
  return s.outcome == "goal" ? kExitOk : kExitNoGoal;
#endif
}

}  // namespace

void add_sim_ros_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<SimRosArgs>();
  auto* cmd = app.add_subcommand("sim-ros", "The scenario's Box2D world as a ROS 1 base, paced by the wall clock "
                                            "(try `ramp bridge` on it); writes summary.json");
  cmd->add_option("SCENARIO", a->scenario, "scenario file")->required();
  cmd->add_option("--seed", a->seed, "override the scenario's seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", a->sets, "KEY=VALUE: override a scenario value by its dotted path (repeatable)");
  cmd->add_option("--out", a->out, "output folder (default results/runs/<name>-sim-ros-<seed>/)");
  cmd->add_flag("--quiet", a->quiet, "print nothing but errors");
  cmd->callback([&action, a] { action = [a] { return sim_ros(*a); }; });
}

}  // namespace ramp::app
