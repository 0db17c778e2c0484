#pragma once
// Antialiased drawing of world geometry through a View: polylines (solid, dashed, dotted),
// bodies with a heading mark, rings, and text that fits a width.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "planner/types.hpp"
#include "render/view.hpp"

namespace ramp::render {

/// Solid polyline through pts[begin, end).
void draw_polyline(cv::Mat& img, const View& view, const std::vector<Vec2>& pts, std::size_t begin, std::size_t end,
                   const cv::Scalar& colour, int width);
/// Dashed polyline: dash and gap lengths along the line [px].
void draw_dashed(cv::Mat& img, const View& view, const std::vector<Vec2>& pts, std::size_t begin, std::size_t end,
                 const cv::Scalar& colour, int width, double dash_px, double gap_px);
/// Dots of `radius_px` every `spacing_px` along the polyline.
void draw_dotted(cv::Mat& img, const View& view, const std::vector<Vec2>& pts, const cv::Scalar& colour,
                 double radius_px, double spacing_px);

/// A footprint placed at a pose: filled, outlined, with a heading mark from 0.4 to 0.92 of its
/// reach ahead (the centre keeps the fill colour).
/// A negative fill colour component draws the outline only; `heading_width` 0 draws no mark.
void draw_body(cv::Mat& img, const View& view, const Footprint& fp, const Pose& pose, const cv::Scalar& fill,
               const cv::Scalar& outline, int outline_width, const cv::Scalar& heading, int heading_width);

/// Circle of a world radius [m] about a world point; width < 0 fills it.
void draw_circle(cv::Mat& img, const View& view, const Vec2& c, double radius_m, const cv::Scalar& colour, int width);

/// Text with its baseline-left at `origin` [px], antialiased.
void draw_text(cv::Mat& img, const std::string& text, cv::Point origin, double font, const cv::Scalar& colour,
               int weight);
/// draw_text for a line drawn anew in every frame (the heads-up line): each character's
/// coverage is drawn once per font and blended in where putText would draw it, rounded to the
/// pixel (putText places characters at fractions of one: they move by at most half a pixel).
/// A tenth of putText's time for a line of ~90 characters. Not shared between threads.
class GlyphCache {
 public:
  void draw(cv::Mat& img, const std::string& text, cv::Point origin, double font, const cv::Scalar& colour,
            int weight);

 private:
  struct Glyph {
    bool ready{false};
    cv::Mat alpha;       ///< coverage 0..255 (8-bit, one channel)
    cv::Point offset;    ///< of alpha's top-left from the character's origin [px]
    int advance{0};      ///< putText's advance at font scale 1 [font units]
  };
  double font_{-1.0};
  int weight_{-1};
  Glyph glyphs_[95];  ///< ' ' .. '~'
};

/// Font scale at most `font` at which `text` is at most `max_width` px wide.
double fit_font(const std::string& text, double font, int weight, int max_width);
/// Width and height [px] of `text`.
cv::Size text_size(const std::string& text, double font, int weight);

/// Vertices of a footprint placed at a pose (world frame); a circle gives an empty list.
std::vector<Vec2> placed_vertices(const Footprint& fp, const Pose& pose);

}  // namespace ramp::render
