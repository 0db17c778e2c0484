#pragma once
// Paints one picture of a recorded run at a sim time: the world (grid, scale, margin, walls,
// static bodies, goal), the path driven so far, the planner's state (population thin, best
// thick, non-holonomic parts apart, knots, executing trajectory, obstacles' predictions), the
// bodies, marks for a pause and a trajectory switch, and the heads-up line.
// The static background is drawn once; the path is added to a copy of it as time advances, so
// painting at increasing times (a video) is cheapest.

#include <string>

#include <opencv2/core.hpp>

#include "render/draw.hpp"
#include "render/layout.hpp"
#include "render/style.hpp"
#include "render/timeline.hpp"
#include "sim/executive.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::render {


class FramePainter {
 public:
  /// Keeps references to `scenario` and `run`: they must outlive the painter.
  FramePainter(const sim::Scenario& scenario, const sim::RunResult& run, const cv::Size& size);

  /// Paint the run as it stood at sim time t into `out` (made `size`, 8-bit BGR).
  /// `label` (e.g. "(a)") starts the heads-up line.
  void paint(double t, cv::Mat& out, const std::string& label = "");

  const Layout& layout() const { return layout_; }
  const Style& style() const { return style_; }
  const Timeline& timeline() const { return timeline_; }
  /// The world without anything that moves.
  const cv::Mat& background() const { return background_; }

  static constexpr double kSwitchFlash = 0.7;  ///< a trajectory switch stays marked this long [s]

 private:
  void paint_background();
  void paint_legend(cv::Mat& img) const;
  void advance_trail(int frame);
  void paint_planner(cv::Mat& img, const planner::Snapshot& s) const;
  void paint_bodies(cv::Mat& img, const sim::Frame& f) const;
  void paint_marks(cv::Mat& img, double t, const sim::Frame& f) const;
  void paint_hud(cv::Mat& img, double t, const sim::Frame& f, const std::string& label) const;
  void paint_banner(cv::Mat& img, double t, const sim::Frame& f) const;
  bool at_end(double t) const { return t >= timeline_.end() - Timeline::kEps; }

  const sim::Scenario& scenario_;
  const sim::RunResult& run_;
  Layout layout_;
  Style style_;
  Timeline timeline_;
  cv::Mat background_;
  cv::Mat trail_;          ///< background plus the path driven up to trail_upto_
  int trail_upto_{0};      ///< last frame drawn into trail_
  int trail_vertex_{0};    ///< frame of the path's last committed vertex
  int trail_switches_{0};  ///< switch events marked on trail_
  mutable GlyphCache hud_glyphs_;  ///< the heads-up line's characters, drawn once
};

}  // namespace ramp::render
