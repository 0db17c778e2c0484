#pragma once
// The renderer as a plugin. `ramp` links no OpenCV, nor what comes with it (FFmpeg, TBB,
// OpenMP, BLAS and the threads some of them start when they load), so that the processes that
// drive robots (`ramp bridge`, `ramp sim-ros`) never load them and every command starts fast.
// `ramp run` loads libramp_render.so, built beside the `ramp` executable, only when it is asked
// for a video or a figure.

#include <cstddef>
#include <string>
#include <vector>

#include "render/request.hpp"
#include "render/video.hpp"
#include "sim/executive.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::render {

/// What the plugin offers; see render/video.hpp and render/figures.hpp.
struct RenderApi {
  /// Layout of the types crossing the boundary, to refuse a plugin of another build.
  struct Abi {
    int version;
    std::size_t scenario, run_result, video_options, figure_request;
    bool operator==(const Abi& o) const {
      return version == o.version && scenario == o.scenario && run_result == o.run_result &&
             video_options == o.video_options && figure_request == o.figure_request;
    }
  };
  static constexpr Abi kAbi{2, sizeof(sim::Scenario), sizeof(sim::RunResult), sizeof(VideoOptions),
                            sizeof(FigureRequest)};

  Abi abi;
  bool (*write_video)(const std::vector<VideoPanel>& panels, const std::string& path, const VideoOptions& options,
                      std::string& error, VideoStats* stats);
  bool (*write_figures)(const sim::Scenario& scenario, const sim::RunResult& run, const FigureRequest& request,
                        std::string& error);
};

/// The plugin's file name, looked for in the folder of the running executable.
inline constexpr const char* kRenderPlugin = "libramp_render.so";
/// The plugin's one exported symbol: extern "C" const RenderApi* ramp_render_api().
inline constexpr const char* kRenderEntry = "ramp_render_api";

/// Load the plugin (once per process); nullptr and `error` set when it cannot be loaded.
const RenderApi* load_renderer(std::string& error);

}  // namespace ramp::render
