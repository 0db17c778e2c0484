// `ramp bridge [--ros 1|2] SCENARIO.yaml`: the planner on a base over ROS 1 or ROS 2, real or
// `ramp sim-ros` (bridge/wall_clock_executive.hpp on the transport of app/ros_transport.hpp);
// goal, limits and topics from the scenario. Exists without that ROS too, and then says so (exit 2).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/planner_modes.hpp"
#include "app/ros_transport.hpp"
#include "app/summary_json.hpp"
#include "planner/registry.hpp"
#include "bridge/halting_base.hpp"
#include "bridge/signal_watch.hpp"
#include "bridge/wall_clock_executive.hpp"
#include "sim/scenario/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace ramp::app {

namespace {

struct BridgeArgs {
  std::string scenario;
  std::vector<std::string> sets;
  long long seed{-1};
  std::string mode;
  std::string out;
  bool quiet{false};
  int ros{1};
};

Json report_json(const sim::Scenario& sc, const bridge::BridgeReport& r) {
  Json j;
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["mode"] = sc.planner.mode;
  j["outcome"] = bridge::to_string(r.outcome);
  j["reason"] = r.reason;
  j["time_to_goal"] = r.time_to_goal ? Json(*r.time_to_goal) : Json(nullptr);
  j["run_time"] = r.run_time;
  j["planning_cycles"] = r.planning_cycles;
  j["planning_hz"] = r.planning_hz;
  j["control_cycles"] = r.control_cycles;
  j["sensing_cycles"] = r.sensing_cycles;
  j["trajectory_switches"] = r.trajectory_switches;
  j["planning_cycle_ms"] = moments_json(r.planning_cycle_ms, true);
  j["command_latency_ms"] = moments_json(r.command_latency_ms, true);
  j["odometry_age_ms"] = moments_json(r.odometry_age_ms, true);
  j["commands"] = r.commands;
  j["stale_stops"] = r.stale_stops;
  j["stale_time"] = r.stale_time;
  j["missing_obstacles"] = r.missing;
  return j;
}

int run_bridge(const BridgeArgs& a) {
  const std::string missing = ros_missing(a.ros, "bridge");
  if (!missing.empty()) {
    std::fprintf(stderr, "%s\n", missing.c_str());
    return kExitBadInput;
  }
  std::vector<std::string> overrides = a.sets;
  if (a.seed >= 0) overrides.push_back("seed=" + std::to_string(a.seed));
  if (!a.mode.empty()) overrides.push_back("planner.mode=" + a.mode);
  const auto loaded = sim::load_scenario_file(resolve_scenario_path(a.scenario), overrides);
  for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
  if (!loaded.errors.empty()) return kExitBadInput;
  const sim::Scenario& sc = *loaded.scenario;
  const auto problems = ros_problems(sc, a.ros, sc.bridge.node);
  for (const auto& p : problems) std::fprintf(stderr, "ramp bridge: %s\n", p.c_str());
  if (!problems.empty()) return kExitBadInput;
  if (!a.out.empty() && fs::exists(a.out) && !fs::is_directory(a.out)) {
    std::fprintf(stderr, "ramp bridge: --out %s: exists and is not a folder\n", a.out.c_str());
    return kExitBadInput;
  }
  if (const planner::PlannerEntry* e = planner::find_planner(sc.planner.mode); e && e->clairvoyant) {
    std::fprintf(stderr,
                 "ramp bridge: planner '%s' is clairvoyant: it needs the obstacles' future, which only the simulator "
                 "knows (ramp run, ramp batch)\n",
                 sc.planner.mode.c_str());
    return kExitBadInput;
  }

  bridge::StopFlag stop;
  std::mutex base_mutex;  // the signal thread halts the base while it lives
  bridge::HaltingBase* base = nullptr;
  // Before the base starts: SIGINT, SIGTERM and SIGHUP send zero velocity at once (and every
  // command after it is zero), then stop the executive.
  bridge::SignalWatch signals([&](int sig) {
    const char* name = bridge::signal_name(sig);
    {
      std::lock_guard<std::mutex> l(base_mutex);
      if (base) base->halt();
    }
    std::fprintf(stderr, "bridge: %s: zero velocity sent, stopping\n", name);
    stop.request(name);
  });
  const bridge::Say say = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };

  bridge::BridgeReport r;
  try {
    const std::unique_ptr<bridge::Base> ros = make_ros_base(sc, a.ros, stop);
    bridge::HaltingBase safe(*ros);
    {
      std::lock_guard<std::mutex> l(base_mutex);
      base = &safe;
    }
    r = bridge::run_wall_clock(safe, sc, bridge::WallClockParams::from(sc), stop, say);
    std::lock_guard<std::mutex> l(base_mutex);
    base = nullptr;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "ramp bridge: %s\n", e.what());
    return stop.requested() ? kExitNoGoal : kExitInternal;
  }

  if (!a.out.empty()) write_file_atomic((fs::path(a.out) / "bridge.json").string(), report_json(sc, r).dump(2) + "\n");
  if (!a.quiet) {
    char when[96];
    if (r.time_to_goal) std::snprintf(when, sizeof when, "goal in %.2f s", *r.time_to_goal);
    else std::snprintf(when, sizeof when, "%s after %.2f s", bridge::to_string(r.outcome), r.run_time);
    std::printf(
        "%s bridge %s: %s; %lld planning cycles (%.0f/s back to back, %.3f ms mean), %lld control / %lld sensing "
        "cycles; command latency p50 %.2f ms, p99 %.2f ms from odometry arrival; %d stale-odometry stops\n",
        sc.name.c_str(), sc.planner.mode.c_str(), when, static_cast<long long>(r.planning_cycles),
        r.planning_hz, r.planning_cycle_ms.mean, static_cast<long long>(r.control_cycles),
        static_cast<long long>(r.sensing_cycles), r.command_latency_ms.p50, r.command_latency_ms.p99, r.stale_stops);
  }
  switch (r.outcome) {
    case bridge::BridgeOutcome::goal: return kExitOk;
    case bridge::BridgeOutcome::fault: return kExitInternal;
    default: return kExitNoGoal;
  }
}

}  // namespace

void add_bridge_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<BridgeArgs>();
  auto* cmd = app.add_subcommand("bridge", "Run the planner on a base over ROS 1 or ROS 2 (a real one or `ramp "
                                           "sim-ros`), paced by the wall clock; goal, limits and topics from the "
                                           "scenario");
  cmd->add_option("SCENARIO", a->scenario, "scenario file")->required();
  cmd->add_option("--seed", a->seed, "override the scenario's seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--ros", a->ros, "1: ROS 1 (a master at ROS_MASTER_URI; the default); 2: ROS 2 over DDS "
                                   "(domain ROS_DOMAIN_ID, Cyclone DDS)")
      ->check(CLI::IsMember({1, 2}));
  cmd->add_option("--mode", a->mode, "override planner.mode")->check(mode_validator());
  cmd->add_option("--set", a->sets, "KEY=VALUE: override a scenario value by its dotted path (repeatable)");
  cmd->add_option("--out", a->out, "also write DIR/bridge.json (outcome, cycle rates, command latency)");
  cmd->add_flag("--quiet", a->quiet, "print nothing but errors and safety messages");
  cmd->callback([&action, a] { action = [a] { return run_bridge(*a); }; });
}

}  // namespace ramp::app
