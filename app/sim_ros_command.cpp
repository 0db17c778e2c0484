// `ramp sim-ros [--ros 1|2] SCENARIO.yaml [--out DIR]`: the Box2D world as a ROS 1 or ROS 2
// base, paced by the wall clock (bridge/sim_ros_world.hpp on the transport of
// app/ros_transport.hpp), for trying `ramp bridge` before a real base; writes summary.json as
// `ramp run` does. Exists without that ROS too, and then says so (exit 2).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/ros_transport.hpp"
#include "app/summary_json.hpp"
#include "bridge/signal_watch.hpp"
#include "sim/scenario/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace ramp::app {

namespace {

struct SimRosArgs {
  std::string scenario;
  std::vector<std::string> sets;
  long long seed{-1};
  std::string out;
  bool quiet{false};
  int ros{1};
};

int sim_ros(const SimRosArgs& a) {
  const std::string missing = ros_missing(a.ros, "sim-ros");
  if (!missing.empty()) {
    std::fprintf(stderr, "%s\n", missing.c_str());
    return kExitBadInput;
  }
  std::vector<std::string> overrides = a.sets;
  if (a.seed >= 0) overrides.push_back("seed=" + std::to_string(a.seed));
  const auto loaded = sim::load_scenario_file(resolve_scenario_path(a.scenario), overrides);
  for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
  if (!loaded.errors.empty()) return kExitBadInput;
  const sim::Scenario& sc = *loaded.scenario;
  const auto problems = ros_problems(sc, a.ros, sc.bridge.node + "_sim");
  for (const auto& p : problems) std::fprintf(stderr, "ramp sim-ros: %s\n", p.c_str());
  if (!problems.empty()) return kExitBadInput;
  const std::string out = !a.out.empty() ? a.out
                                         : (fs::path("results") / "runs" /
                                            (sc.name + "-sim-ros-" + std::to_string(sc.seed)))
                                               .string();
  if (fs::exists(out) && !fs::is_directory(out)) {
    std::fprintf(stderr, "ramp sim-ros: --out %s: exists and is not a folder\n", out.c_str());
    return kExitBadInput;
  }

  bridge::StopFlag stop;
  // Before the world starts: SIGINT, SIGTERM and SIGHUP end the run as a timeout.
  bridge::SignalWatch signals([&](int sig) { stop.request(bridge::signal_name(sig)); });
  const bridge::Say say = [&](const std::string& s) {
    if (!a.quiet) std::fprintf(stderr, "%s\n", s.c_str());
  };
  sim::RunSummary s;
  try {
    s = run_ros_sim(sc, a.ros, stop, say);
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
}

}  // namespace

void add_sim_ros_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<SimRosArgs>();
  auto* cmd = app.add_subcommand("sim-ros", "The scenario's Box2D world as a ROS 1 or ROS 2 base, paced by the "
                                            "wall clock (try `ramp bridge` on it); writes summary.json");
  cmd->add_option("SCENARIO", a->scenario, "scenario file")->required();
  cmd->add_option("--seed", a->seed, "override the scenario's seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--ros", a->ros, "1: ROS 1 (a master at ROS_MASTER_URI; the default); 2: ROS 2 over DDS "
                                   "(domain ROS_DOMAIN_ID, Cyclone DDS)")
      ->check(CLI::IsMember({1, 2}));
  cmd->add_option("--set", a->sets, "KEY=VALUE: override a scenario value by its dotted path (repeatable)");
  cmd->add_option("--out", a->out, "output folder (default results/runs/<name>-sim-ros-<seed>/)");
  cmd->add_flag("--quiet", a->quiet, "print nothing but errors");
  cmd->callback([&action, a] { action = [a] { return sim_ros(*a); }; });
}

}  // namespace ramp::app
