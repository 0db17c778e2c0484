#pragma once
// Headless rendering of a recorded run to an H.264 MP4 (OpenCV's writer on FFmpeg, 'avc1').
// One frame per 1/fps of sim time from the start to the outcome: round(duration x fps)
// frames, the last showing the end. Drawing runs in its own thread, one frame ahead of the
// encoder.

#include <string>

#include "sim/executive.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::render {

struct VideoOptions {
  double fps{30.0};   ///< frames per second of sim time
  int width{960};     ///< [px], even (H.264 in 4:2:0)
  int height{960};    ///< [px], even
};

/// Where the time of a write_video call went.
struct VideoStats {
  int frames{0};
  double draw_s{0.0};    ///< wall time spent drawing frames [s]
  double encode_s{0.0};  ///< wall time spent in the encoder, including the final flush [s]
  double wall_s{0.0};    ///< whole call [s]
};

/// Why `options` cannot be rendered (e.g. an odd size); empty when they can.
std::string check_video_options(const VideoOptions& options);

/// Render `run` of `scenario` to `path`. Returns false and sets `error` on failure; never
/// leaves a partial file at `path`. Fills `stats` when given.
bool write_video(const sim::Scenario& scenario, const sim::RunResult& run, const std::string& path,
                 const VideoOptions& options, std::string& error, VideoStats* stats = nullptr);

}  // namespace ramp::render
