// `ramp run [SCENARIO.yaml] [options]` (../CLI.md). With `--mode A,B,... --video FILE.mp4` the
// listed planners run on the same seed and the video shows them side by side.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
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
#include "render/video.hpp"
#include "sim/executive.hpp"
#include "sim/scenario/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace ramp::app {

namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  long long seed{-1};
  std::string mode;  ///< one planner, or a comma list with --video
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

int usage(const std::string& why) {
  std::fprintf(stderr, "ramp run: %s\n", why.c_str());
  return kExitBadInput;
}

/// The modes of --mode: "" (the scenario's own), one, or a comma list. Empty and `why` set if wrong.
std::vector<std::string> parse_modes(const std::string& arg, std::string& why) {
  std::vector<std::string> modes;
  if (arg.empty()) return {""};
  std::stringstream in(arg);
  for (std::string m; std::getline(in, m, ',');) {
    if (const std::string w = check_mode(m); !w.empty()) {
      why = "--mode: " + w;
      return {};
    }
    for (const auto& seen : modes)
      if (seen == m) {
        why = "--mode: '" + m + "' is given twice";
        return {};
      }
    modes.push_back(m);
  }
  if (modes.empty()) why = "--mode: give a planner";
  return modes;
}

/// One line on stdout for a finished run.
void say_run(const sim::RunSummary& s, const std::string& out) {
  char when[96];
  if (s.time_to_goal) std::snprintf(when, sizeof when, "goal in %.2f s", *s.time_to_goal);
  else std::snprintf(when, sizeof when, "%s at %.2f s", s.outcome.c_str(), s.sim_time);
  std::printf(
      "%s %s seed %llu: %s, path %.2f m, %lld planning / %lld control / %lld sensing cycles, "
      "planning cycle %.3f ms mean (p99 %.3f ms), %.0fx real time -> %s\n",
      s.scenario.c_str(), s.mode.c_str(), static_cast<unsigned long long>(s.seed), when, s.path_length,
      static_cast<long long>(s.planning_cycles), static_cast<long long>(s.control_cycles),
      static_cast<long long>(s.sensing_cycles), s.planning_cycle_ms.mean, s.planning_cycle_ms.p99, s.realtime_factor,
      out.c_str());
  if (!s.fault.empty()) std::fprintf(stderr, "ramp run: planner fault: %s\n", s.fault.c_str());
}

int run(const RunArgs& a) {
  std::string why;
  const std::vector<std::string> modes = parse_modes(a.mode, why);
  if (modes.empty()) return usage(why);
  const bool compare = modes.size() > 1;
  if (compare && a.video.empty()) return usage("--mode with several planners needs --video FILE.mp4");
  if (compare && (!a.trace.empty() || a.realtime || !a.snapshots.empty() || !a.figures.path_figure.empty()))
    return usage("--mode with several planners takes only --video (no --trace, --realtime or figures)");

  // Every scenario first: bad input runs and writes nothing.
  const std::string path = a.scenario.empty() ? default_scenario_path() : resolve_scenario_path(a.scenario);
  std::vector<sim::Scenario> scenarios;
  for (const std::string& mode : modes) {
    std::vector<std::string> overrides = a.sets;
    if (a.seed >= 0) overrides.push_back("seed=" + std::to_string(a.seed));
    if (!mode.empty()) overrides.push_back("planner.mode=" + mode);
    const auto loaded = sim::load_scenario_file(path, overrides);
    for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
    if (!loaded.errors.empty()) return kExitBadInput;
    scenarios.push_back(*loaded.scenario);
  }
  render::VideoOptions video = a.video_options;
  video.height = video.width;  // --video-size is square

  // Check every output before running, so bad usage writes nothing.
  if (!a.video.empty()) {
    std::string bad = render::check_output_path(a.video, ".mp4");
    if (bad.empty()) bad = render::check_video_options(video, static_cast<int>(modes.size()));
    if (!bad.empty()) return usage("--video " + a.video + ": " + bad);
  }
  render::FigureRequest figures = a.figures;
  if (a.snapshots.size() == 2) {
    figures.count = parse_count(a.snapshots[0]);
    figures.snapshots = a.snapshots[1];
  }
  if (const std::string bad = render::validate(figures); !bad.empty()) return usage(bad);
  if (!a.trace.empty() && fs::is_directory(a.trace)) return usage("--trace " + a.trace + ": is a folder, give a file name");
  std::vector<std::string> outs;
  for (const sim::Scenario& sc : scenarios) {
    const std::string own = sc.name + "-" + sc.planner.mode + "-" + std::to_string(sc.seed);
    const std::string out = a.out.empty() ? (fs::path("results") / "runs" / own).string()
                                          : compare ? (fs::path(a.out) / sc.planner.mode).string() : a.out;
    if (fs::exists(out) && !fs::is_directory(out)) return usage("--out " + out + ": exists and is not a folder");
    outs.push_back(out);
  }

  // The renderer is loaded only for a video or a figure, and before the runs: a missing one
  // leaves nothing written.
  const render::RenderApi* renderer = nullptr;
  if (!a.video.empty() || figures.any()) {
    renderer = render::load_renderer(why);
    if (!renderer) {
      std::fprintf(stderr, "ramp run: %s\n", why.c_str());
      return kExitInternal;
    }
  }

  sim::RunOptions opt;
  opt.realtime = a.realtime;
  opt.record_planner = !a.video.empty() || figures.any();
  std::vector<sim::RunResult> results;
  for (const sim::Scenario& sc : scenarios) results.push_back(sim::run_scenario(sc, opt));

  for (std::size_t i = 0; i < results.size(); ++i) make_dirs(outs[i]);
  if (!a.trace.empty()) write_file_atomic(a.trace, trace_csv(results[0].recording));
  if (!a.video.empty()) {
    std::vector<render::VideoPanel> panels;
    for (std::size_t i = 0; i < results.size(); ++i)
      panels.push_back({&scenarios[i], &results[i],
                        compare ? scenarios[i].planner.mode + ": " + render::outcome_text(results[i].summary, true) : ""});
    std::string err;
    render::VideoStats vs;
    if (!renderer->write_video(panels, a.video, video, err, &vs)) {
      std::fprintf(stderr, "ramp run: --video %s: %s\n", a.video.c_str(), err.c_str());
      return kExitInternal;
    }
    const double sim_s = vs.frames / video.fps;
    if (!a.quiet)
      std::printf("video %s: %d frames of %zu run(s) in %.2f s (%.1fx real time; drawing %.0f, encoding %.0f frames/s)\n",
                  a.video.c_str(), vs.frames, results.size(), vs.wall_s, vs.wall_s > 0 ? sim_s / vs.wall_s : 0.0,
                  vs.draw_s > 0 ? vs.frames / vs.draw_s : 0.0, vs.encode_s > 0 ? vs.frames / vs.encode_s : 0.0);
  }
  if (figures.any()) {
    std::string err;
    if (!renderer->write_figures(scenarios[0], results[0], figures, err)) {
      std::fprintf(stderr, "ramp run: %s\n", err.c_str());
      return kExitInternal;
    }
  }
  int code = kExitOk;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const sim::RunSummary& s = results[i].summary;
    write_file_atomic((fs::path(outs[i]) / "summary.json").string(), summary_to_json(s).dump(2) + "\n");
    if (!a.quiet) say_run(s, outs[i]);
    if (s.outcome == "fault") code = kExitInternal;
    else if (s.outcome != "goal" && code == kExitOk) code = kExitNoGoal;
  }
  return code;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run one scenario headless and deterministically (default: " +
                                            std::string("scenarios/paper-three-dynamic.yaml)"));
  cmd->add_option("SCENARIO", a->scenario, "scenario file");
  cmd->add_option("--seed", a->seed, "override the scenario's seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--mode", a->mode,
                  "override planner.mode: " + planner::planner_names() +
                      "; with --video, a comma list (e.g. hybrid,dwa) runs those planners on the same seed and renders "
                      "them side by side");
  cmd->add_option("--set", a->sets, "KEY=VALUE: override a scenario value by its dotted path (repeatable)")
      ->allow_extra_args(false);  // one value each: a scenario after it stays a scenario
  cmd->add_option("--out", a->out,
                  "output folder (default results/runs/<name>-<mode>-<seed>/; with several modes DIR/<mode>/)");
  cmd->add_option("--video", a->video, "also render the run to an H.264 MP4, headless");
  cmd->add_option("--video-fps", a->video_options.fps, "video frames per second of sim time")
      ->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--video-size", a->video_options.width, "width and height of a run's picture [px]")
      ->check(CLI::Range(64, 4096));
  cmd->add_option("--video-preset", a->video_options.preset,
                  "x264 preset: ultrafast (fastest, largest file) ... veryslow; default ultrafast");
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
