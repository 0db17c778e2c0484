#pragma once
// Headless rendering of recorded runs to an H.264 MP4 (render/mp4_encoder.hpp: libx264 with a
// chosen preset). One frame per 1/fps of sim time from the start to the end of the longest run:
// round(duration x fps) frames, the last showing the end. Several runs (a comparison of
// planners on one seed) are drawn side by side, each in its panel with its label. Drawing runs
// in its own thread, ahead of the encoder, which has threads of its own.

#include <string>
#include <vector>

#include "render/request.hpp"
#include "sim/executive.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::render {

/// One run in a video: its scenario, its recording and summary, the label of its panel
/// ("" for none; a comparison labels each panel with its planner and outcome).
struct VideoPanel {
  const sim::Scenario* scenario{nullptr};
  const sim::RunResult* run{nullptr};
  std::string label;
};

/// Render `panels` (at most 9, panel_columns() x panel_rows()) to `path`. Returns false and
/// sets `error` on failure; never leaves a partial file at `path`. Fills `stats` when given.
bool write_video(const std::vector<VideoPanel>& panels, const std::string& path, const VideoOptions& options,
                 std::string& error, VideoStats* stats = nullptr);

}  // namespace ramp::render
