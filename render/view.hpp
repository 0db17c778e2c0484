#pragma once
// The world-to-pixel transform of a picture: a box of the world [m] fitted, centred and
// uniformly scaled, into a rectangle of the image [px]; world y up, image y down.
// Pixel coordinates follow OpenCV's drawing convention (pixel (i, j) is centred at (i, j)).

#include <cmath>

#include <opencv2/core.hpp>

#include "planner/types.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::render {

/// Fixed-point bits of coordinates handed to OpenCV's drawing calls (1/16 px).
constexpr int kShift = 4;

/// An axis-aligned box of the world [m].
struct WorldBox {
  double x0{0.0}, y0{0.0}, x1{1.0}, y1{1.0};  ///< [m]
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

/// What a picture of `scenario` shows: the planning region and its margin (or its walls).
WorldBox world_box(const sim::Scenario& scenario);

class View {
 public:
  View() = default;
  /// Fit `box` into `area` (keeping the aspect ratio, centred).
  View(const WorldBox& box, const cv::Rect& area);

  /// Pixel coordinates (sub-pixel) of a world point.
  cv::Point2d to_pixel(const Vec2& p) const {
    return {ox_ + scale_ * (p.x() - box_.x0), oy_ + scale_ * (box_.y1 - p.y())};
  }
  /// The pixel a world point falls in.
  cv::Point pixel(const Vec2& p) const {
    const cv::Point2d q = to_pixel(p);
    return {static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))};
  }
  /// Fixed-point coordinates for drawing with shift kShift.
  cv::Point fixed(const Vec2& p) const {
    const cv::Point2d q = to_pixel(p);
    return {static_cast<int>(std::lround(q.x * (1 << kShift))), static_cast<int>(std::lround(q.y * (1 << kShift)))};
  }
  /// The world point at pixel coordinates q.
  Vec2 to_world(const cv::Point2d& q) const { return {box_.x0 + (q.x - ox_) / scale_, box_.y1 - (q.y - oy_) / scale_}; }

  double scale() const { return scale_; }  ///< [px/m]
  const WorldBox& box() const { return box_; }
  /// The pixels the box covers.
  cv::Rect box_rect() const;

 private:
  WorldBox box_;
  double scale_{1.0};
  double ox_{0.0}, oy_{0.0};  ///< pixel coordinates of the box's left and top edges
};

}  // namespace ramp::render
