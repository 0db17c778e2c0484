#pragma once
// Where things go in a picture of a run: a heads-up band on top, the world in the middle, a
// band at the bottom for the legend and for banners (pause, switch, outcome).

#include <opencv2/core.hpp>

#include "render/view.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::render {

struct Layout {
  cv::Size size;    ///< whole picture [px]
  cv::Rect hud;     ///< top band: time, mode, cycles, speed
  cv::Rect world;   ///< where the world box is fitted
  cv::Rect band;    ///< bottom band: legend or banner
  View view;        ///< world to pixels
};

/// Layout of a `size` picture of `scenario`'s world.
Layout make_layout(const sim::Scenario& scenario, const cv::Size& size);

}  // namespace ramp::render
