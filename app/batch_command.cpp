// `ramp batch SCENARIO.yaml... [options]` and `ramp batch --merge DIR...` (../CLI.md).
// Exit codes: 0 all outputs written (whatever the runs' outcomes); 1 internal error, or the
// plots failed (runs.csv, summary.json and tables.md are written); 2 bad input or usage:
// nothing ran and nothing was written.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <sched.h>

#include "app/batch_plots.hpp"
#include "app/batch_progress.hpp"
#include "app/batch_results.hpp"
#include "app/batch_runner.hpp"
#include "app/batch_scenes.hpp"
#include "app/batch_spec.hpp"
#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/planner_modes.hpp"
#include "planner/registry.hpp"

namespace fs = std::filesystem;

namespace ramp::app {

namespace {

struct BatchArgs {
  std::vector<std::string> scenarios;
  int runs{10};
  std::string seeds;
  std::vector<std::string> modes{"hybrid", "holonomic"};
  int jobs{0};  ///< 0: all cores
  std::vector<std::string> sets;
  std::string shard;
  std::string out;
  std::vector<std::string> merge;
  std::string isolation{"process"};
  double run_timeout{0.0};  ///< [s]; 0: the scenario's duration
  bool no_plots{false};
  bool quiet{false};
};

int usage(const std::string& message) {
  std::fprintf(stderr, "ramp batch: %s\n", message.c_str());
  return kExitBadInput;
}

/// results/batch/<date>-<name>/ with the first scenario's name.
std::string default_out(const std::vector<std::string>& names) {
  char date[16];
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::localtime_r(&now, &tm);
  std::strftime(date, sizeof date, "%Y-%m-%d", &tm);
  std::string name = names.empty() ? "batch" : names.front();
  if (names.size() > 1) name += "-and-" + std::to_string(names.size() - 1) + "-more";
  return (fs::path("results") / "batch" / (std::string(date) + "-" + name)).string();
}

/// Cores this process may run on (its affinity mask: what taskset or a Slurm allocation
/// grants, not every core of the node).
int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int check_out(const std::string& out) {
  if (fs::exists(out) && !fs::is_directory(out)) return usage("--out " + out + ": exists and is not a folder");
  return kExitOk;
}

/// Write the outputs and plots; print the closing line. Returns the exit code.
int finish(const BatchArgs& a, const std::string& out, const BatchInfo& info, const std::vector<RunRecord>& records,
           double wall_s, const RunnerStats* stats = nullptr) {
  write_results(out, info, records);
  std::map<std::string, std::size_t> counts;
  for (const auto& r : records) ++counts[r.row.value("outcome", std::string("?"))];
  std::string plots_failed;
  if (!a.no_plots) plots_failed = make_plots(out);
  if (!a.quiet) {
    std::string tally;
    for (const char* o : {"goal", "collision", "timeout", "stopped_short", "fault", "error", "hung", "crashed"})
      if (counts.count(o)) tally += std::string(tally.empty() ? "" : ", ") + o + " " + std::to_string(counts[o]);
    if (wall_s >= 0)
      std::printf("batch: %zu runs in %.1f s (%.1f runs/s): %s -> %s\n", records.size(), wall_s,
                  wall_s > 0 ? records.size() / wall_s : 0.0, tally.empty() ? "no runs" : tally.c_str(), out.c_str());
    else
      std::printf("batch: merged %zu runs: %s -> %s\n", records.size(), tally.empty() ? "no runs" : tally.c_str(),
                  out.c_str());
    if (stats && stats->workers_started > 0)
      std::printf("batch: %zu worker process%s started, the largest resident memory of one %.1f MiB\n",
                  stats->workers_started, stats->workers_started == 1 ? "" : "es", stats->max_rss_kb / 1024.0);
    else if (stats)
      std::printf("batch: resident memory of this process at most %.1f MiB\n", stats->max_rss_kb / 1024.0);
    const std::size_t failed = counts["error"] + counts["hung"] + counts["crashed"];
    if (failed) std::printf("batch: %zu runs failed (see the failure column of %s/runs.csv)\n", failed, out.c_str());
  }
  if (!plots_failed.empty()) {
    std::fprintf(stderr, "ramp batch: plots failed: %s; runs.csv, summary.json and tables.md are written in %s\n",
                 plots_failed.c_str(), out.c_str());
    return kExitInternal;
  }
  return kExitOk;
}

int run_merge(const BatchArgs& a) {
  BatchInfo info;
  std::vector<RunRecord> records;
  std::size_t missing = 0;
  std::string why;
  if (!merge_results(a.merge, info, records, missing, why)) return usage("--merge: " + why);
  const std::string out = a.out.empty() ? default_out(info.scenarios) : a.out;
  if (const int e = check_out(out)) return e;
  if (missing)
    std::fprintf(stderr, "ramp batch: --merge: %zu of the batch's %zu runs are in none of the folders; merging the %zu there are\n",
                 missing, info.runs_in_batch, records.size());
  return finish(a, out, info, records, -1.0);
}

int run_batch(const BatchArgs& a) {
  if (a.scenarios.empty()) return usage("give one or more SCENARIO.yaml files or gen:FAMILY specs, or --merge DIR...");
  BatchSpec spec;
  std::string why;
  if (!a.seeds.empty()) {
    if (!parse_seed_range(a.seeds, spec.seeds, why)) return usage("--seeds " + why);
  } else {
    spec.seeds = {1, static_cast<std::uint64_t>(a.runs)};
  }
  std::vector<std::string> modes = a.modes;
  if (modes == std::vector<std::string>{"all"}) {  // every planner this build has
    modes.clear();
    for (const planner::PlannerEntry& e : planner::planner_registry())
      if (e.make) modes.push_back(e.name);
  }
  for (const auto& m : modes) {
    if (const std::string why = check_mode(m); !why.empty()) return usage("--modes: " + why);
    if (std::count(modes.begin(), modes.end(), m) > 1) return usage("--modes: '" + m + "' is given twice");
  }
  if (modes.empty()) return usage("--modes: give at least one mode");
  spec.modes = modes;
  spec.sets = a.sets;
  Shard shard;
  if (!a.shard.empty() && !parse_shard(a.shard, shard, why)) return usage("--shard " + why);
  try {
    check_fault_environment();
  } catch (const std::exception& e) {
    return usage(e.what());
  }

  // Load every scenario in every mode before anything runs.
  bool loaded_all = true;
  for (const auto& file : a.scenarios) {
    BatchScenario bs;
    if (!load_batch_scenario(file, spec, bs)) {
      loaded_all = false;
      continue;
    }
    for (const auto& other : spec.scenarios)
      if (other.name() == bs.name())
        return usage(file + ": a scenario named '" + bs.name() + "' is already in the batch (" + other.file + ")");
    spec.scenarios.push_back(std::move(bs));
  }
  if (!loaded_all) return usage("a scenario did not load; nothing ran");

  std::vector<std::string> names;
  for (const auto& s : spec.scenarios) names.push_back(s.name());
  const std::string out = a.out.empty() ? default_out(names) : a.out;
  if (const int e = check_out(out)) return e;

  const std::vector<RunSpec> all = run_list(spec);
  const auto [begin, end] = shard_range(all.size(), shard);
  // Generated families: the scene of each seed this shard runs.
  if (!generate_batch_scenes(spec, std::vector<RunSpec>(all.begin() + begin, all.begin() + end)))
    return usage("a generated scene did not load; nothing ran");
  std::vector<RunJob> jobs;
  for (std::size_t i = begin; i < end; ++i)
    jobs.push_back({&spec.scenarios[all[i].scenario].scene(all[i].mode, all[i].seed), all[i].seed});

  RunnerOptions opt;
  opt.jobs = a.jobs > 0 ? a.jobs : available_cores();
  opt.isolation = a.isolation == "thread" ? Isolation::thread : Isolation::process;
  opt.budget_s = a.run_timeout;
  if (!a.quiet) {
    std::fprintf(stderr, "batch: %zu scenario%s x %zu mode%s x %zu seeds = %zu runs", spec.scenarios.size(),
                 spec.scenarios.size() == 1 ? "" : "s", spec.modes.size(), spec.modes.size() == 1 ? "" : "s",
                 spec.seeds.size(), all.size());
    if (!shard.whole()) std::fprintf(stderr, "; shard %s: runs %zu-%zu", shard.str().c_str(), begin + 1, end);
    const bool threads = opt.isolation == Isolation::thread;
    std::fprintf(stderr, "; %d %s%s -> %s\n", opt.jobs, threads ? "thread" : "worker process",
                 opt.jobs == 1 ? "" : threads ? "s" : "es", out.c_str());
  }
  Progress progress(stderr, !a.quiet, stderr_is_terminal());
  opt.on_progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };

  const auto t0 = std::chrono::steady_clock::now();
  RunnerStats stats;
  std::vector<RunOutput> outputs = execute_runs(jobs, opt, &stats);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish(outputs.size(), jobs.size());

  BatchInfo info;
  info.definition = spec.definition();
  info.id = batch_id(info.definition);
  info.scenarios = names;
  info.modes = spec.modes;
  for (const auto& s : spec.scenarios) info.setups.push_back(scenario_setup(s.modes.front()));
  info.shards = {shard.str()};
  info.runs_in_batch = all.size();
  std::vector<RunRecord> records;
  for (std::size_t i = begin; i < end; ++i) {
    RunOutput& o = outputs[i - begin];
    records.push_back({all[i].scenario, all[i].mode, all[i].seed, std::move(o.row), std::move(o.path)});
  }
  return finish(a, out, info, records, wall_s, &stats);
}

}  // namespace

void add_batch_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<BatchArgs>();
  auto* cmd = app.add_subcommand("batch", "Run many seeds of scenarios in each mode in parallel; write runs.csv, "
                                          "summary.json, tables.md (the paper's Tables I and II) and plots");
  auto* scenarios = cmd->add_option(
      "SCENARIO", a->scenarios,
      "scenario files, or generated scenes gen:FAMILY[:KNOB=VALUE,...] (e.g. gen:crowd:obstacles=12,speed=0.3): each "
      "seed runs the family's scene of that seed, made in memory (`ramp generate --list`)");
  auto* runs = cmd->add_option("--runs", a->runs, "seeds 1..N (default 10)")->check(CLI::Range(1, 10'000'000));
  auto* seeds = cmd->add_option("--seeds", a->seeds, "A-B: an explicit seed range instead of --runs")->excludes(runs);
  auto* modes = cmd->add_option("--modes", a->modes, "comma list of modes (default hybrid,holonomic) of " + planner::planner_names() +
                                                  ", or all: every mode this build has")
                    ->delimiter(',')
                    ->allow_extra_args(false);
  auto* jobs = cmd->add_option("--jobs", a->jobs, "runs at a time (default: all cores this process may use)")->check(CLI::Range(1, 4096));
  auto* sets = cmd->add_option("--set", a->sets, "KEY=VALUE: override a scenario value in every run (repeatable)")
                   ->allow_extra_args(false);  // one value each: a scenario after it stays a scenario
  auto* shard = cmd->add_option("--shard", a->shard, "I/N: run only the I-th of N equal parts of the run list");
  cmd->add_option("--out", a->out, "output folder (default results/batch/<date>-<name>/)");
  auto* merge = cmd->add_option("--merge", a->merge, "DIR...: combine the outputs of shards of one batch");
  auto* isolation = cmd->add_option("--isolation", a->isolation,
                                    "process (default): a pool of forked worker processes, a run that crashes or "
                                    "hangs is recorded; thread: worker threads, a crash ends the batch")
                        ->check(CLI::IsMember({"process", "thread"}));
  auto* timeout = cmd->add_option("--run-timeout", a->run_timeout,
                                  "wall-clock budget of one run [s] (default: the scenario's duration, at least 10 s)")
                      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-plots", a->no_plots, "write no PNG plots");
  cmd->add_flag("--quiet", a->quiet, "print nothing but errors");
  for (auto* o : {scenarios, runs, seeds, modes, jobs, sets, shard, isolation, timeout}) merge->excludes(o);
  cmd->callback([&action, a] { action = [a] { return a->merge.empty() ? run_batch(*a) : run_merge(*a); }; });
}

}  // namespace ramp::app
