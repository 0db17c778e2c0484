#pragma once
// What `ramp run` asks the renderer for, checked before the run. No OpenCV here: the drawing
// and the encoding live in the renderer plugin (render/plugin.hpp).

#include <string>
#include <vector>

#include "sim/run_summary.hpp"

namespace ramp::render {

struct VideoOptions {
  double fps{30.0};   ///< frames per second of sim time
  int width{960};     ///< [px] of one run's panel, even (H.264 in 4:2:0)
  int height{960};    ///< [px] of one run's panel, even
  std::string preset{"ultrafast"};  ///< x264 preset, ultrafast (fastest, largest) ... veryslow
};

/// Where the time of a write_video call went.
struct VideoStats {
  int frames{0};
  double draw_s{0.0};    ///< wall time spent drawing frames [s]
  double encode_s{0.0};  ///< wall time spent in the encoder, including the final flush [s]
  double wall_s{0.0};    ///< whole call [s]
};

/// The stills `ramp run` was asked for.
struct FigureRequest {
  std::string snapshots;       ///< strip PNG path ("" for none)
  int count{0};                ///< panels of the strip, evenly spaced from start to end
  std::vector<double> times;   ///< or at these sim times [s] (then count must equal their number)
  std::string path_figure;     ///< Fig. 4-style PNG path ("" for none)
  int size{640};               ///< side of a strip panel and of the path figure [px]

  bool any() const { return !snapshots.empty() || !path_figure.empty(); }
};

/// Why `options` cannot be rendered (e.g. an odd size, an unknown preset); empty when they can.
/// `panels`: runs side by side (a comparison), each of the options' size.
std::string check_video_options(const VideoOptions& options, int panels = 1);

/// Columns and rows of a comparison of `panels` runs: up to 3 side by side, then more rows.
inline int panel_columns(int panels) { return panels < 3 ? panels : 3; }
inline int panel_rows(int panels) { return (panels + panel_columns(panels) - 1) / panel_columns(panels); }

/// What is wrong with `request` (count < 1, a name not ending in .png, an unwritable folder,
/// a negative time ...); empty when it can be drawn. Creates nothing.
std::string validate(const FigureRequest& request);

/// "GOAL 15.64 s", "COLLISION", ... (shorter) or "GOAL reached in 15.64 s, path ...": a run's end.
std::string outcome_text(const sim::RunSummary& summary, bool shorter);

}  // namespace ramp::render
