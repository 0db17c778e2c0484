#include "render/draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

namespace ramp::render {

namespace {
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kOne = 1 << kShift;  ///< one pixel in fixed point

cv::Point fixed_px(const cv::Point2d& q) {
  return {static_cast<int>(std::lround(q.x * kOne)), static_cast<int>(std::lround(q.y * kOne))};
}
}  // namespace

void draw_polyline(cv::Mat& img, const View& view, const std::vector<Vec2>& pts, std::size_t begin, std::size_t end,
                   const cv::Scalar& colour, int width) {
  end = std::min(end, pts.size());
  if (end < begin + 2) return;
  std::vector<cv::Point> q;
  q.reserve(end - begin);
  for (std::size_t i = begin; i < end; ++i) {
    const cv::Point p = view.fixed(pts[i]);
    if (q.empty() || p != q.back()) q.push_back(p);
  }
  if (q.size() < 2) return;
  cv::polylines(img, q, false, colour, width, cv::LINE_AA, kShift);
}

void draw_dashed(cv::Mat& img, const View& view, const std::vector<Vec2>& pts, std::size_t begin, std::size_t end,
                 const cv::Scalar& colour, int width, double dash_px, double gap_px) {
  end = std::min(end, pts.size());
  if (end < begin + 2) return;
  const double period = dash_px + gap_px;
  double along = 0.0;  // distance along the line at the start of the current segment [px]
  for (std::size_t i = begin + 1; i < end; ++i) {
    const cv::Point2d a = view.to_pixel(pts[i - 1]), b = view.to_pixel(pts[i]);
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 0.0) continue;
    double s = 0.0;
    while (s < len) {
      const double phase = std::fmod(along + s, period);
      const bool on = phase < dash_px;
      const double step = std::min(len - s, on ? dash_px - phase : period - phase);
      if (on) {
        const cv::Point2d p = a + (b - a) * (s / len), r = a + (b - a) * ((s + step) / len);
        cv::line(img, fixed_px(p), fixed_px(r), colour, width, cv::LINE_AA, kShift);
      }
      s += std::max(step, 1e-6);
    }
    along += len;
  }
}

void draw_dotted(cv::Mat& img, const View& view, const std::vector<Vec2>& pts, const cv::Scalar& colour,
                 double radius_px, double spacing_px) {
  if (pts.empty()) return;
  const int r = std::max(1, static_cast<int>(std::lround(radius_px * kOne)));
  double next = 0.0, along = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const cv::Point2d b = view.to_pixel(pts[i]);
    if (i == 0) {
      cv::circle(img, fixed_px(b), r, colour, -1, cv::LINE_AA, kShift);
      next = spacing_px;
      continue;
    }
    const cv::Point2d a = view.to_pixel(pts[i - 1]);
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    while (next <= along + len && len > 0.0) {
      cv::circle(img, fixed_px(a + (b - a) * ((next - along) / len)), r, colour, -1, cv::LINE_AA, kShift);
      next += spacing_px;
    }
    along += len;
  }
}

std::vector<Vec2> placed_vertices(const Footprint& fp, const Pose& pose) {
  std::vector<Vec2> out;
  out.reserve(fp.vertices.size());
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const Vec2& v : fp.vertices) out.emplace_back(pose.x + c * v.x() - s * v.y(), pose.y + s * v.x() + c * v.y());
  return out;
}

void draw_body(cv::Mat& img, const View& view, const Footprint& fp, const Pose& pose, const cv::Scalar& fill,
               const cv::Scalar& outline, int outline_width, const cv::Scalar& heading, int heading_width) {
  const bool filled = fill[0] >= 0 && fill[1] >= 0 && fill[2] >= 0;
  const Vec2 c(pose.x, pose.y);
  if (fp.circle || fp.vertices.size() < 3) {
    const int r = std::max(1, static_cast<int>(std::lround(fp.radius * view.scale() * kOne)));
    if (filled) cv::circle(img, view.fixed(c), r, fill, -1, cv::LINE_AA, kShift);
    if (outline_width > 0) cv::circle(img, view.fixed(c), r, outline, outline_width, cv::LINE_AA, kShift);
  } else {
    std::vector<cv::Point> q;
    for (const Vec2& v : placed_vertices(fp, pose)) q.push_back(view.fixed(v));
    if (filled) cv::fillConvexPoly(img, q, fill, cv::LINE_AA, kShift);
    if (outline_width > 0) cv::polylines(img, q, true, outline, outline_width, cv::LINE_AA, kShift);
  }
  if (heading_width > 0) {
    // Reach of the mark: the footprint's extent straight ahead (the circumradius for a circle).
    double reach = fp.radius;
    if (!fp.circle && !fp.vertices.empty()) {
      reach = 0.0;
      for (const Vec2& v : fp.vertices) reach = std::max(reach, v.x());
    }
    const Vec2 dir(std::cos(pose.theta), std::sin(pose.theta));
    cv::line(img, view.fixed(c + dir * (0.4 * reach)), view.fixed(c + dir * (0.92 * reach)), heading, heading_width,
             cv::LINE_AA, kShift);
  }
}

void draw_circle(cv::Mat& img, const View& view, const Vec2& c, double radius_m, const cv::Scalar& colour, int width) {
  const int r = std::max(1, static_cast<int>(std::lround(radius_m * view.scale() * kOne)));
  cv::circle(img, view.fixed(c), r, colour, width < 0 ? -1 : width, cv::LINE_AA, kShift);
}

void draw_text(cv::Mat& img, const std::string& text, cv::Point origin, double font, const cv::Scalar& colour,
               int weight) {
  cv::putText(img, text, origin, kFont, font, colour, weight, cv::LINE_AA);
}

void GlyphCache::draw(cv::Mat& img, const std::string& text, cv::Point origin, double font, const cv::Scalar& colour,
                      int weight) {
  for (const char ch : text)
    if (ch < ' ' || ch > '~' || img.type() != CV_8UC3) return draw_text(img, text, origin, font, colour, weight);
  if (font != font_ || weight != weight_) {
    for (Glyph& g : glyphs_) g = Glyph{};
    font_ = font;
    weight_ = weight;
  }
  const long hscale = std::lround(font * 65536.0);  // putText's: 16.16 fixed point per font unit
  long along = 0;                                    // [1/65536 px]
  const cv::Rect frame(0, 0, img.cols, img.rows);
  for (const char ch : text) {
    Glyph& g = glyphs_[ch - ' '];
    if (!g.ready) {
      int baseline = 0;
      const std::string one(1, ch);
      g.advance = cv::getTextSize(one, kFont, 1.0, 0, &baseline).width;
      const int pad = weight + 2 + static_cast<int>(std::ceil(8.0 * font));
      const int up = static_cast<int>(std::ceil(32.0 * font)) + pad;  // room above the baseline [px]
      cv::Mat m(2 * up, static_cast<int>(std::ceil(g.advance * font)) + 2 * pad, CV_8UC1, cv::Scalar(0));
      cv::putText(m, one, {pad, up}, kFont, font, cv::Scalar(255), weight, cv::LINE_AA);
      const cv::Rect ink = cv::boundingRect(m);
      g.alpha = m(ink).clone();
      g.offset = {ink.x - pad, ink.y - up};
      g.ready = true;
    }
    const cv::Point at(origin.x + static_cast<int>((along + 32768) >> 16), origin.y);
    along += g.advance * hscale;
    if (g.alpha.empty()) continue;  // a space
    const cv::Point corner = at + g.offset;
    const cv::Rect box = cv::Rect(corner, g.alpha.size()) & frame;
    for (int y = box.y; y < box.y + box.height; ++y) {
      const std::uint8_t* a = g.alpha.ptr<std::uint8_t>(y - corner.y);
      std::uint8_t* p = img.ptr<std::uint8_t>(y);
      for (int x = box.x; x < box.x + box.width; ++x) {
        const int k = a[x - corner.x];
        if (k == 0) continue;
        for (int c = 0; c < 3; ++c) {
          const int v = p[3 * x + c], d = (static_cast<int>(colour[c]) - v) * k;
          p[3 * x + c] = static_cast<std::uint8_t>(v + (d + (d >= 0 ? 127 : -127)) / 255);
        }
      }
    }
  }
}

cv::Size text_size(const std::string& text, double font, int weight) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, font, weight, &baseline);
}

double fit_font(const std::string& text, double font, int weight, int max_width) {
  const int w = text_size(text, font, weight).width;
  return w <= max_width || w == 0 ? font : font * max_width / w;
}

}  // namespace ramp::render
