// The entry point of libramp_render.so (render/plugin.hpp).

#include "render/plugin.hpp"

#include "render/figures.hpp"
#include "render/video.hpp"

namespace {

bool write_video(const std::vector<ramp::render::VideoPanel>& panels, const std::string& path,
                 const ramp::render::VideoOptions& options, std::string& error, ramp::render::VideoStats* stats) {
  return ramp::render::write_video(panels, path, options, error, stats);
}

constexpr ramp::render::RenderApi kApi{ramp::render::RenderApi::kAbi, write_video, ramp::render::write_figures};

}  // namespace

extern "C" __attribute__((visibility("default"))) const ramp::render::RenderApi* ramp_render_api() { return &kApi; }
