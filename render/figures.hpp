#pragma once
// Still figures of a recorded run, as in the paper: a strip of snapshots side by side
// (Figs. 5-7) and the executed path coloured by which trajectory the robot was following
// (Fig. 4, from the planner snapshots' executing trajectory ids).

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/request.hpp"
#include "sim/executive.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::render {

/// Panels of `panel` x `panel` px at sim `times` [s] (clamped to the run), left to right,
/// labelled (a), (b), ...: an image of times.size() * panel by panel px.
cv::Mat snapshot_strip(const sim::Scenario& scenario, const sim::RunResult& run, const std::vector<double>& times,
                       int panel);

/// The executed path coloured by the id of the trajectory executed at each step, numbered at
/// each change, with the obstacles' paths thin: a `size` x `size` px image.
cv::Mat path_figure(const sim::Scenario& scenario, const sim::RunResult& run, int size);

/// Pieces of the executed path: [begin, end) physics frames over which one trajectory id was
/// executed (id 0 throughout when the recording has no snapshots).
struct PathPiece {
  int begin{0};
  int end{0};
  std::uint64_t id{0};
};
std::vector<PathPiece> path_pieces(const sim::Recording& rec);

/// Draw and write the requested stills. False and `error` set on failure.
bool write_figures(const sim::Scenario& scenario, const sim::RunResult& run, const FigureRequest& request,
                   std::string& error);

/// Write `image` as a PNG at `path` through a temporary file and a rename.
bool write_png(const cv::Mat& image, const std::string& path, std::string& error);

}  // namespace ramp::render
