// `ramp run [SCENARIO.yaml] [options]` (../CLI.md).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/planner_modes.hpp"
#include "app/summary_json.hpp"
#include "app/trace_csv.hpp"
#include "planner/registry.hpp"
#include "render/output_file.hpp"
#include "render/plugin.hpp"
#include "sim/executive.hpp"
#include "sim/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace ramp::app {

namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  long long seed{-1};
  std::string mode;
  std::string out;
  std::string video;
  std::string trace;
  bool realtime{false};
  bool quiet{false};
  render::VideoOptions video_options;
  std::vector<std::string> snapshots;  ///< K FILE.png
  render::FigureRequest figures;
};

/// A whole number 0..1000 as given, else -1.
int parse_count(const std::string& s) {
  char* end = nullptr;
  const long k = std::strtol(s.c_str(), &end, 10);
  return !s.empty() && *end == '\0' && k >= 0 && k <= 1000 ? static_cast<int>(k) : -1;
}

int run(const RunArgs& a) {
  const std::string path = a.scenario.empty() ? default_scenario_path() : resolve_scenario_path(a.scenario);
  std::vector<std::string> overrides = a.sets;
  if (a.seed >= 0) overrides.push_back("seed=" + std::to_string(a.seed));
  if (!a.mode.empty()) overrides.push_back("planner.mode=" + a.mode);
  const auto loaded = sim::load_scenario_file(path, overrides);
  for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
  if (!loaded.errors.empty()) return kExitBadInput;
  const sim::Scenario& sc = *loaded.scenario;
  render::VideoOptions video = a.video_options;
  video.height = video.width;  // --video-size is square

  // Check every output before running, so bad usage writes nothing.
  if (!a.video.empty()) {
    std::string why = render::check_output_path(a.video, ".mp4");
    if (why.empty()) why = render::check_video_options(video);
    if (!why.empty()) {
      std::fprintf(stderr, "ramp run: --video %s: %s\n", a.video.c_str(), why.c_str());
      return kExitBadInput;
    }
  }
  render::FigureRequest figures = a.figures;
  if (a.snapshots.size() == 2) {
    figures.count = parse_count(a.snapshots[0]);
    figures.snapshots = a.snapshots[1];
  }
  if (const std::string why = render::validate(figures); !why.empty()) {
    std::fprintf(stderr, "ramp run: %s\n", why.c_str());
    return kExitBadInput;
  }
  if (!a.trace.empty() && fs::is_directory(a.trace)) {
    std::fprintf(stderr, "ramp run: --trace %s: is a folder, give a file name\n", a.trace.c_str());
    return kExitBadInput;
  }
  const std::string out = !a.out.empty() ? a.out
                                         : (fs::path("results") / "runs" /
                                            (sc.name + "-" + sc.planner.mode + "-" +
                                             std::to_string(sc.seed)))
                                               .string();
  if (fs::exists(out) && !fs::is_directory(out)) {
    std::fprintf(stderr, "ramp run: --out %s: exists and is not a folder\n", out.c_str());
    return kExitBadInput;
  }

  // The renderer is loaded only for a video or a figure, and before the run: a missing one
  // leaves nothing written.
  const render::RenderApi* renderer = nullptr;
  if (!a.video.empty() || figures.any()) {
    std::string why;
    renderer = render::load_renderer(why);
    if (!renderer) {
      std::fprintf(stderr, "ramp run: %s\n", why.c_str());
      return kExitInternal;
    }
  }

  sim::RunOptions opt;
  opt.realtime = a.realtime;
  opt.record_planner = !a.video.empty() || figures.any();
  const sim::RunResult result = sim::run_scenario(sc, opt);
  const sim::RunSummary& s = result.summary;

  make_dirs(out);
  if (!a.trace.empty()) write_file_atomic(a.trace, trace_csv(result.recording));
  if (!a.video.empty()) {
    std::string err;
    render::VideoStats vs;
    if (!renderer->write_video(sc, result, a.video, video, err, &vs)) {
      std::fprintf(stderr, "ramp run: --video %s: %s\n", a.video.c_str(), err.c_str());
      return kExitInternal;
    }
    if (!a.quiet)
      std::printf("video %s: %d frames in %.2f s (%.1fx real time; drawing %.0f, encoding %.0f frames/s)\n",
                  a.video.c_str(), vs.frames, vs.wall_s, vs.wall_s > 0 ? s.sim_time / vs.wall_s : 0.0,
                  vs.draw_s > 0 ? vs.frames / vs.draw_s : 0.0, vs.encode_s > 0 ? vs.frames / vs.encode_s : 0.0);
  }
  if (figures.any()) {
    std::string err;
    if (!renderer->write_figures(sc, result, figures, err)) {
      std::fprintf(stderr, "ramp run: %s\n", err.c_str());
      return kExitInternal;
    }
  }
  write_file_atomic((fs::path(out) / "summary.json").string(), summary_to_json(s).dump(2) + "\n");

  if (!a.quiet) {
    char when[64];
    if (s.time_to_goal) std::snprintf(when, sizeof when, "goal in %.2f s", *s.time_to_goal);
    else std::snprintf(when, sizeof when, "%s at %.2f s", s.outcome.c_str(), s.sim_time);
    std::printf(
        "%s %s seed %llu: %s, path %.2f m, %lld planning / %lld control / %lld sensing cycles, "
        "planning cycle %.3f ms mean (p99 %.3f ms), %.0fx real time -> %s\n",
        s.scenario.c_str(), s.mode.c_str(), static_cast<unsigned long long>(s.seed), when, s.path_length,
        static_cast<long long>(s.planning_cycles), static_cast<long long>(s.control_cycles),
        static_cast<long long>(s.sensing_cycles), s.planning_cycle_ms.mean, s.planning_cycle_ms.p99,
        s.realtime_factor, out.c_str());
  }
  return s.outcome == "goal" ? kExitOk : kExitNoGoal;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run one scenario headless and deterministically (default: " +
                                            std::string("scenarios/paper-three-dynamic.yaml)"));
  cmd->add_option("SCENARIO", a->scenario, "scenario file");
  cmd->add_option("--seed", a->seed, "override the scenario's seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--mode", a->mode, "override planner.mode: " + planner::planner_names())->check(mode_validator());
  cmd->add_option("--set", a->sets, "KEY=VALUE: override a scenario value by its dotted path (repeatable)")
      ->allow_extra_args(false);  // one value each: a scenario after it stays a scenario
  cmd->add_option("--out", a->out, "output folder (default results/runs/<name>-<mode>-<seed>/)");
  cmd->add_option("--video", a->video, "also render the run to an H.264 MP4, headless");
  cmd->add_option("--video-fps", a->video_options.fps, "video frames per second of sim time")
      ->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--video-size", a->video_options.width, "video width and height [px]")
      ->check(CLI::Range(64, 4096));
  cmd->add_option("--snapshots", a->snapshots, "K FILE.png: K frames evenly spaced from start to end, side by side")
      ->expected(2);
  cmd->add_option("--snapshot-times", a->figures.times, "T1,T2,...: the --snapshots frames at these sim times [s]")
      ->delimiter(',');
  cmd->add_option("--path-figure", a->figures.path_figure,
                  "FILE.png: the executed path coloured by the trajectory followed (the paper's Fig. 4)");
  cmd->add_option("--figure-size", a->figures.size, "side of a --snapshots panel and of the --path-figure [px]");
  cmd->add_option("--trace", a->trace, "also write the per-step trace CSV");
  cmd->add_flag("--realtime", a->realtime, "pace to the wall clock, planner in its own thread (not deterministic)");
  cmd->add_flag("--quiet", a->quiet, "print nothing but errors");
  cmd->callback([&action, a] { action = [a] { return run(*a); }; });
}

}  // namespace ramp::app
