// Rendering speed: the paper scenario's video (seed 1, hybrid, recorded once) written to an MP4
// per iteration at the defaults (960x960, 30 fps), for x264 presets, and a comparison of two
// planners side by side.
//   BM_Video/PRESET        counters: realtime_factor (sim seconds of video per wall second),
//                          draw_fps and encode_fps (frames per second of each stage),
//                          cpu_ms_per_frame (CPU time of the whole process, all threads, per
//                          frame: what a quiet 2-core machine has 2 x 1000 / 30 ms of at 10x)
//   BM_VideoCompare2       hybrid and holonomic side by side (1920x960), the default preset
// Target (issue 11): realtime_factor >= 10 for a single run at the defaults on 2 cores.

#include <benchmark/benchmark.h>

#include <ctime>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/video.hpp"
#include "sim/executive.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp;

namespace {

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

const char* const kPresets[] = {"ultrafast", "superfast", "veryfast", "medium"};

struct Recorded {
  sim::Scenario scenario;
  sim::RunResult run;
};

Recorded record(const std::string& mode) {
  const auto loaded = sim::load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/paper-three-dynamic.yaml",
                                              {"planner.mode=" + mode});
  Recorded r{*loaded.scenario, {}};
  sim::RunOptions opt;
  opt.record_planner = true;
  r.run = sim::run_scenario(r.scenario, opt);
  return r;
}

void video_counters(benchmark::State& st, const std::vector<render::VideoPanel>& panels, const std::string& preset) {
  render::VideoOptions o;
  o.preset = preset;
  const std::string path = (std::filesystem::temp_directory_path() / "ramp_bench_video.mp4").string();
  render::VideoStats total;
  double cpu_s = 0.0;
  for (auto _ : st) {
    const double cpu0 = process_cpu_s();
    std::string error;
    render::VideoStats s;
    if (!render::write_video(panels, path, o, error, &s)) {
      st.SkipWithError(error.c_str());
      return;
    }
    total.frames += s.frames;
    total.draw_s += s.draw_s;
    total.encode_s += s.encode_s;
    total.wall_s += s.wall_s;
    cpu_s += process_cpu_s() - cpu0;
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  st.counters["realtime_factor"] = total.wall_s > 0 ? total.frames / o.fps / total.wall_s : 0.0;
  st.counters["draw_fps"] = total.draw_s > 0 ? total.frames / total.draw_s : 0.0;
  st.counters["encode_fps"] = total.encode_s > 0 ? total.frames / total.encode_s : 0.0;
  st.counters["cpu_ms_per_frame"] = total.frames > 0 ? 1e3 * cpu_s / total.frames : 0.0;
}

void BM_Video(benchmark::State& st) {
  static const Recorded hybrid = record("hybrid");
  video_counters(st, {{&hybrid.scenario, &hybrid.run, ""}}, kPresets[st.range(0)]);
  st.SetLabel(kPresets[st.range(0)]);
}

void BM_VideoCompare2(benchmark::State& st) {
  static const Recorded hybrid = record("hybrid"), holonomic = record("holonomic");
  video_counters(st, {{&hybrid.scenario, &hybrid.run, "hybrid"}, {&holonomic.scenario, &holonomic.run, "holonomic"}},
                 render::VideoOptions{}.preset);
}

}  // namespace

BENCHMARK(BM_Video)->DenseRange(0, 3)->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_VideoCompare2)->Iterations(2)->Unit(benchmark::kSecond)->UseRealTime();
