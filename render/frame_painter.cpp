#include "render/frame_painter.hpp"

#include "render/request.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "render/draw.hpp"

namespace ramp::render {

namespace {

using Kind = sim::Event::Kind;
constexpr double kTrailStep = 3.0;  ///< the driven path gets a vertex every this many pixels [px]

/// Text centred vertically in `box`, starting `x` px from its left.
void band_text(cv::Mat& img, const cv::Rect& box, int x, const std::string& text, double font, int weight,
               const cv::Scalar& colour, GlyphCache* glyphs = nullptr) {
  const cv::Size ts = text_size(text, font, weight);
  const cv::Point at(box.x + x, box.y + (box.height + ts.height) / 2);
  if (glyphs) glyphs->draw(img, text, at, font, colour, weight);
  else draw_text(img, text, at, font, colour, weight);
}

/// An obstacle's predicted centres: dots along them and a ring at the last one.
void paint_prediction(cv::Mat& img, const View& v, const Style& st, const std::vector<Vec2>& p) {
  if (p.empty()) return;
  draw_dotted(img, v, p, colour::prediction, 1.7 * st.unit + 0.3, 8.0 * st.unit + 2.0);
  cv::circle(img, v.fixed(p.back()), static_cast<int>(std::lround((3.5 * st.unit + 1.0) * (1 << kShift))),
             colour::prediction, st.medium, cv::LINE_AA, kShift);
}

void paint_knots(cv::Mat& img, const View& v, const std::vector<Vec2>& knots, const cv::Scalar& fill, double r_px,
                 const cv::Scalar& ring) {
  const int r = std::max(1, static_cast<int>(std::lround(r_px * (1 << kShift))));
  for (const Vec2& k : knots) {
    cv::circle(img, v.fixed(k), r, fill, -1, cv::LINE_AA, kShift);
    cv::circle(img, v.fixed(k), r, ring, 1, cv::LINE_AA, kShift);
  }
}

/// One trajectory: the non-holonomic part [0, nonholonomic_end) in one style, the rest in another.
void paint_trajectory(cv::Mat& img, const View& v, const planner::TrajectoryView& tr, const cv::Scalar& nh,
                      int nh_width, const cv::Scalar& rest, int rest_width, bool dashed) {
  const std::size_t n = tr.points.size();
  const std::size_t split = static_cast<std::size_t>(std::clamp(tr.nonholonomic_end, 0, static_cast<int>(n)));
  auto line = [&](std::size_t a, std::size_t b, const cv::Scalar& c, int w) {
    if (dashed) draw_dashed(img, v, tr.points, a, b, c, w, 6.0, 5.0);
    else draw_polyline(img, v, tr.points, a, b, c, w);
  };
  if (split < n) line(split > 0 ? split - 1 : 0, n, rest, rest_width);
  if (split > 0) line(0, std::min(split + 1, n), nh, nh_width);
}


/// The outcome's colour, light enough to read on the dark heads-up band.
cv::Scalar outcome_ink(const sim::RunSummary& s) {
  if (s.outcome == "goal") return {120, 235, 120};
  if (s.outcome == "collision") return {120, 120, 255};
  return {210, 210, 210};
}

cv::Scalar outcome_colour(const sim::RunSummary& s) {
  if (s.outcome == "goal") return colour::success;
  if (s.outcome == "collision") return colour::failure;
  return colour::neutral;
}

}  // namespace


FramePainter::FramePainter(const sim::Scenario& scenario, const sim::RunResult& run, const cv::Size& size)
    : scenario_(scenario),
      run_(run),
      layout_(make_layout(scenario, size)),
      style_(Style::for_size(size)),
      timeline_(run.recording) {
  paint_background();
  trail_ = background_.clone();
}

void FramePainter::paint_background() {
  const View& v = layout_.view;
  const Style& st = style_;
  background_.create(layout_.size, CV_8UC3);
  background_.setTo(colour::outside);
  const WorldBox& b = v.box();
  const double w = scenario_.world.size[0], h = scenario_.world.size[1];

  // Margin, region, 1 m grid over both (lines at whole metres), borders.
  cv::rectangle(background_, v.box_rect(), colour::margin, cv::FILLED);
  cv::rectangle(background_, v.fixed({0.0, h}), v.fixed({w, 0.0}), colour::region, cv::FILLED, cv::LINE_8, kShift);
  for (double x = std::ceil(b.x0); x <= b.x1; x += 1.0)
    cv::line(background_, v.fixed({x, b.y0}), v.fixed({x, b.y1}), colour::grid, 1, cv::LINE_AA, kShift);
  for (double y = std::ceil(b.y0); y <= b.y1; y += 1.0)
    cv::line(background_, v.fixed({b.x0, y}), v.fixed({b.x1, y}), colour::grid, 1, cv::LINE_AA, kShift);
  cv::rectangle(background_, v.fixed({0.0, h}), v.fixed({w, 0.0}), colour::region_border, st.medium, cv::LINE_AA,
                kShift);
  const double label_font = 0.42 * std::max(st.unit, 0.6);
  if (!scenario_.world.walls && scenario_.world.margin >= 0.25) {
    // Metre labels along the region's bottom and left edges, in the margin.
    for (int x = 0; x <= static_cast<int>(w + 1e-9); ++x) {
      const std::string s = std::to_string(x);
      const cv::Size ts = text_size(s, label_font, 1);
      const cv::Point p = v.pixel({static_cast<double>(x), 0.0});
      draw_text(background_, s, {p.x - ts.width / 2, p.y + ts.height + 6}, label_font, colour::region_border, 1);
    }
    for (int y = 1; y <= static_cast<int>(h + 1e-9); ++y) {
      const std::string s = std::to_string(y);
      const cv::Size ts = text_size(s, label_font, 1);
      const cv::Point p = v.pixel({0.0, static_cast<double>(y)});
      draw_text(background_, s, {p.x - ts.width - 6, p.y + ts.height / 2}, label_font, colour::region_border, 1);
    }
  }
  if (scenario_.world.walls) {
    constexpr double t = 0.1;  // wall thickness, as sim/world.cpp [m]
    cv::rectangle(background_, v.fixed({-t, h + t}), v.fixed({0.0, -t}), colour::edge, cv::FILLED, cv::LINE_AA, kShift);
    cv::rectangle(background_, v.fixed({w, h + t}), v.fixed({w + t, -t}), colour::edge, cv::FILLED, cv::LINE_AA, kShift);
    cv::rectangle(background_, v.fixed({-t, 0.0}), v.fixed({w + t, -t}), colour::edge, cv::FILLED, cv::LINE_AA, kShift);
    cv::rectangle(background_, v.fixed({-t, h + t}), v.fixed({w + t, h}), colour::edge, cv::FILLED, cv::LINE_AA, kShift);
  } else {
    cv::rectangle(background_, v.fixed({b.x0, b.y1}), v.fixed({b.x1, b.y0}), colour::edge, st.medium, cv::LINE_AA,
                  kShift);
  }

  // Scale bar: 1 m below the world box's left end when there is room (a wide world), else in
  // the box's lower-left corner.
  {
    const cv::Rect r = v.box_rect();
    const int len = static_cast<int>(std::lround(v.scale()));
    const int tick = std::max(3, static_cast<int>(4 * st.unit));
    const int room = layout_.world.y + layout_.world.height - (r.y + r.height);  // [px] below the box
    const int x0 = r.x + std::max(8, r.width / 40);
    const int y0 = room >= 40 * st.unit + 12 ? r.y + r.height + static_cast<int>(24 * st.unit) + 8
                                            : r.y + r.height - std::max(10, r.height / 30);
    cv::line(background_, {x0, y0}, {x0 + len, y0}, colour::text_dark, st.medium, cv::LINE_AA);
    cv::line(background_, {x0, y0 - tick}, {x0, y0 + tick}, colour::text_dark, st.medium, cv::LINE_AA);
    cv::line(background_, {x0 + len, y0 - tick}, {x0 + len, y0 + tick}, colour::text_dark, st.medium, cv::LINE_AA);
    const cv::Size ts = text_size("1 m", label_font, 1);
    draw_text(background_, "1 m", {x0 + (len - ts.width) / 2, y0 - tick - 3}, label_font, colour::text_dark, 1);
  }

  // Goal: the tolerance disc, its dashed rim, a cross at the centre.
  const Vec2 g = scenario_.robot.goal;
  const double tol = scenario_.robot.goal_tolerance;
  draw_circle(background_, v, g, tol, colour::goal_fill, -1);
  std::vector<Vec2> rim;
  for (int i = 0; i <= 72; ++i) rim.emplace_back(g + tol * Vec2(std::cos(i * kPi / 36), std::sin(i * kPi / 36)));
  draw_dashed(background_, v, rim, 0, rim.size(), colour::goal, st.medium, 7.0 * st.unit + 2, 5.0 * st.unit + 2);
  const double c = std::min(tol, 0.08);
  cv::line(background_, v.fixed(g + Vec2(-c, -c)), v.fixed(g + Vec2(c, c)), colour::goal, st.medium, cv::LINE_AA, kShift);
  cv::line(background_, v.fixed(g + Vec2(-c, c)), v.fixed(g + Vec2(c, -c)), colour::goal, st.medium, cv::LINE_AA, kShift);
  if (scenario_.robot.has_goal_theta) {
    const Vec2 d(std::cos(scenario_.robot.goal_theta), std::sin(scenario_.robot.goal_theta));
    cv::arrowedLine(background_, v.fixed(g), v.fixed(g + d * tol), colour::goal, st.medium, cv::LINE_AA, kShift, 0.3);
  }

  // Static bodies where they stand.
  const auto& rec = run_.recording;
  if (!rec.frames.empty())
    for (std::size_t i = 0; i < rec.footprints.size(); ++i)
      if (i < rec.is_static.size() && rec.is_static[i] && i < rec.frames[0].bodies.size())
        draw_body(background_, v, rec.footprints[i], rec.frames[0].bodies[i].pose, colour::static_body,
                  colour::static_outline, st.medium, colour::heading, 0);

  background_(layout_.hud).setTo(colour::hud_back);
  background_(layout_.band).setTo(colour::legend_back);
  cv::line(background_, layout_.band.tl(), {layout_.band.x + layout_.band.width, layout_.band.y}, colour::region_border, 1);
  paint_legend(background_);
}

void FramePainter::paint_legend(cv::Mat& img) const {
  const Style& st = style_;
  const cv::Rect& band = layout_.band;
  struct Item {
    const char* name;
    int kind;  // 0 filled square, 1 line, 2 dots, 3 ring, 4 dashes
    cv::Scalar c;
    int width;
  };
  const Item items[] = {{"robot", 0, colour::robot, 0},           {"obstacle", 0, colour::obstacle, 0},
                        {"predicted", 2, colour::prediction, 0},   {"population", 1, colour::population, st.thin},
                        {"best", 1, colour::best, st.thick},       {"Bezier part", 1, colour::best_nh, st.thicker},
                        {"executing", 4, colour::executing, st.medium}, {"knot", 3, colour::knot, 0},
                        {"driven", 1, colour::path, st.path},      {"goal", 3, colour::goal, 0}};
  const int n = static_cast<int>(sizeof items / sizeof items[0]);
  const int sw = std::max(10, band.height * 3 / 5);  // swatch size [px]
  const int gap = std::max(4, sw / 3);
  double font = 0.9 * st.font;
  int total = 0;
  for (const Item& it : items) total += sw + gap + text_size(it.name, font, 1).width + 2 * gap;
  if (total > band.width - 2 * gap) font *= double(band.width - 2 * gap - n * (sw + 3 * gap)) / (total - n * (sw + 3 * gap));
  int x = band.x + gap;
  const int cy = band.y + band.height / 2;
  for (const Item& it : items) {
    const cv::Rect box(x, cy - sw / 2, sw, sw);
    switch (it.kind) {
      case 0: cv::rectangle(img, box, it.c, cv::FILLED); break;
      case 1: cv::line(img, {x, cy}, {x + sw, cy}, it.c, it.width, cv::LINE_AA); break;
      case 2:
        for (int k = 0; k < 3; ++k) cv::circle(img, {x + sw / 6 + k * sw / 3, cy}, std::max(1, sw / 9), it.c, -1, cv::LINE_AA);
        break;
      case 3: cv::circle(img, {x + sw / 2, cy}, sw / 3, it.c, std::max(1, sw / 7), cv::LINE_AA); break;
      default:
        cv::line(img, {x, cy}, {x + sw * 2 / 5, cy}, it.c, it.width, cv::LINE_AA);
        cv::line(img, {x + sw * 3 / 5, cy}, {x + sw, cy}, it.c, it.width, cv::LINE_AA);
        break;
    }
    x += sw + gap;
    band_text(img, band, x - band.x, it.name, font, 1, colour::text_dark);
    x += text_size(it.name, font, 1).width + 2 * gap;
  }
}

void FramePainter::advance_trail(int frame) {
  const auto& rec = run_.recording;
  if (frame < trail_upto_) {
    background_.copyTo(trail_);
    trail_upto_ = trail_vertex_ = trail_switches_ = 0;
  }
  const View& v = layout_.view;
  auto pos = [&](int i) { return Vec2(rec.frames[i].bodies[0].pose.x, rec.frames[i].bodies[0].pose.y); };
  for (int j = trail_upto_ + 1; j <= frame; ++j) {
    const cv::Point2d a = v.to_pixel(pos(trail_vertex_)), b = v.to_pixel(pos(j));
    if (std::hypot(b.x - a.x, b.y - a.y) >= kTrailStep) {
      cv::line(trail_, v.fixed(pos(trail_vertex_)), v.fixed(pos(j)), colour::path, style_.path, cv::LINE_AA, kShift);
      trail_vertex_ = j;
    }
  }
  trail_upto_ = std::max(trail_upto_, frame);
  // Where the robot switched trajectories: amber dots on the path.
  const double t = rec.frames[frame].t;
  const int switches = timeline_.count(Kind::trajectory_switch, t);
  if (switches > trail_switches_) {
    int k = 0;
    for (const auto& e : rec.events) {
      if (e.kind != Kind::trajectory_switch) continue;
      if (k++ < trail_switches_) continue;
      if (e.t > t + Timeline::kEps) break;
      const int fi = timeline_.frame_at(e.t);
      const double r = 3.0 * style_.unit + 1.5;
      cv::circle(trail_, v.fixed(pos(fi)), static_cast<int>(std::lround(r * (1 << kShift))), colour::switched, -1,
                 cv::LINE_AA, kShift);
      cv::circle(trail_, v.fixed(pos(fi)), static_cast<int>(std::lround(r * (1 << kShift))), colour::path, 1,
                 cv::LINE_AA, kShift);
    }
    trail_switches_ = switches;
  }
}

void FramePainter::paint_planner(cv::Mat& img, const planner::Snapshot& s) const {
  const View& v = layout_.view;
  const Style& st = style_;
  // predictions[i] is of body i + 1; a static body's is a point on it, not worth a mark.
  const auto& is_static = run_.recording.is_static;
  for (std::size_t i = 0; i < s.predictions.size(); ++i)
    if (i + 1 >= is_static.size() || !is_static[i + 1]) paint_prediction(img, v, st, s.predictions[i]);
  const int n = static_cast<int>(s.population.size());
  for (int i = 0; i < n; ++i) {
    if (i == s.best) continue;
    const auto& tr = s.population[i];
    paint_trajectory(img, v, tr, tr.feasible ? colour::population_nh : colour::infeasible, st.thin,
                     tr.feasible ? colour::population : colour::infeasible, st.thin, !tr.feasible);
    paint_knots(img, v, tr.knots, colour::population, 2.0 * st.unit + 0.5, colour::population);
  }
  const bool has_best = s.best >= 0 && s.best < n;
  if (!s.executing.points.empty() && (!has_best || s.executing.id != s.population[s.best].id))
    paint_trajectory(img, v, s.executing, colour::executing, st.medium, colour::executing, st.medium, true);
  if (has_best) {
    const auto& b = s.population[s.best];
    paint_trajectory(img, v, b, colour::best_nh, st.thicker, colour::best, st.thick, false);
    paint_knots(img, v, b.knots, colour::knot, 3.5 * st.unit + 1.0, colour::region);
  }
}

void FramePainter::paint_bodies(cv::Mat& img, const sim::Frame& f) const {
  const auto& rec = run_.recording;
  const View& v = layout_.view;
  const int hw = std::max(1, static_cast<int>(std::lround(4.0 * style_.unit)));
  for (std::size_t i = 1; i < f.bodies.size() && i < rec.footprints.size(); ++i) {
    if (i < rec.is_static.size() && rec.is_static[i]) continue;  // in the background
    draw_body(img, v, rec.footprints[i], f.bodies[i].pose, colour::obstacle, colour::obstacle_outline, style_.medium,
              colour::heading, hw);
  }
  if (!f.bodies.empty() && !rec.footprints.empty())
    draw_body(img, v, rec.footprints[0], f.bodies[0].pose, colour::robot, colour::robot_outline, style_.medium,
              colour::heading, hw);
}

void FramePainter::paint_marks(cv::Mat& img, double t, const sim::Frame& f) const {
  if (f.bodies.empty() || run_.recording.footprints.empty()) return;
  const View& v = layout_.view;
  const Vec2 c(f.bodies[0].pose.x, f.bodies[0].pose.y);
  const double r = run_.recording.footprints[0].radius;
  const double ts = timeline_.last(Kind::trajectory_switch, t);
  if (ts >= 0.0 && t - ts < kSwitchFlash) {
    // A ring that widens and thins out over the flash.
    const double age = (t - ts) / kSwitchFlash;
    const int w = std::max(1, static_cast<int>(std::lround(style_.thicker * (1.0 - age)))) + 1;
    draw_circle(img, v, c, r * (1.35 + 0.5 * age), colour::switched, w);
  }
  if (f.paused) draw_circle(img, v, c, r * 1.3, colour::pause, style_.thick);
  if (at_end(t) && run_.summary.outcome == "collision") {
    const double d = r * 0.9;
    cv::line(img, v.fixed(c + Vec2(-d, -d)), v.fixed(c + Vec2(d, d)), colour::failure, style_.thicker, cv::LINE_AA, kShift);
    cv::line(img, v.fixed(c + Vec2(-d, d)), v.fixed(c + Vec2(d, -d)), colour::failure, style_.thicker, cv::LINE_AA, kShift);
  }
}

void FramePainter::paint_hud(cv::Mat& img, double t, const sim::Frame& f, const std::string& label) const {
  const cv::Rect& hud = layout_.hud;
  const int pad = std::max(4, hud.height / 3);
  const auto& b0 = f.bodies.empty() ? sim::BodyKinematics{} : f.bodies[0];
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s%st %.2f s   %s   control cycles %d   switches %d   v %.2f m/s   w %+.2f rad/s",
                label.c_str(), label.empty() ? "" : "  ", t, scenario_.planner.mode.c_str(),
                timeline_.count(Kind::control_cycle, t), timeline_.count(Kind::trajectory_switch, t), b0.v, b0.w);
  int room = hud.width - 2 * pad;
  if (at_end(t)) {
    const std::string o = outcome_text(run_.summary, true);
    const int ow = text_size(o, style_.font, style_.font_weight).width;
    band_text(img, hud, hud.width - pad - ow, o, style_.font, style_.font_weight, outcome_ink(run_.summary));
    room -= ow + pad;
  }
  band_text(img, hud, pad, buf, fit_font(buf, style_.font, style_.font_weight, room), style_.font_weight,
            colour::hud_text, &hud_glyphs_);
}

void FramePainter::paint_banner(cv::Mat& img, double t, const sim::Frame& f) const {
  std::string text;
  cv::Scalar back, ink = colour::hud_text;
  const double ts = timeline_.last(Kind::trajectory_switch, t);
  if (at_end(t)) {
    text = outcome_text(run_.summary, false);
    back = outcome_colour(run_.summary);
  } else if (f.paused) {
    text = "PAUSED: imminent collision";
    back = colour::pause;
  } else if (ts >= 0.0 && t - ts < kSwitchFlash) {
    text = "TRAJECTORY SWITCH #" + std::to_string(timeline_.count(Kind::trajectory_switch, t));
    back = colour::switched;
    ink = colour::text_dark;
  } else {
    return;  // the legend stays
  }
  const cv::Rect& band = layout_.band;
  img(band).setTo(back);
  const int weight = style_.font_weight;
  const double font = fit_font(text, 1.1 * style_.font, weight, band.width - 20);
  band_text(img, band, (band.width - text_size(text, font, weight).width) / 2, text, font, weight, ink);
}

void FramePainter::paint(double t, cv::Mat& out, const std::string& label) {
  const auto& rec = run_.recording;
  if (rec.frames.empty()) {
    background_.copyTo(out);
    return;
  }
  const int fi = timeline_.frame_at(t);
  advance_trail(fi);
  trail_.copyTo(out);
  const sim::Frame& f = rec.frames[fi];
  if (fi != trail_vertex_ && !f.bodies.empty()) {
    // The bit of path since the last committed vertex.
    const auto& a = rec.frames[trail_vertex_].bodies[0].pose;
    cv::line(out, layout_.view.fixed({a.x, a.y}), layout_.view.fixed({f.bodies[0].pose.x, f.bodies[0].pose.y}),
             colour::path, style_.path, cv::LINE_AA, kShift);
  }
  const int si = timeline_.snapshot_at(t);
  if (si >= 0) paint_planner(out, rec.snapshots[si]);
  paint_bodies(out, f);
  paint_marks(out, t, f);
  // Whatever reached beyond the world (a prediction, a ring) is cut off at the bands.
  background_(layout_.hud).copyTo(out(layout_.hud));
  background_(layout_.band).copyTo(out(layout_.band));
  paint_hud(out, t, f, label);
  paint_banner(out, t, f);
}

}  // namespace ramp::render
