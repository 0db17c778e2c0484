#include "render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <opencv2/imgproc.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
}

#include "render/draw.hpp"
#include "render/frame_painter.hpp"
#include "render/output_file.hpp"
#include "render/style.hpp"
#include "render/timeline.hpp"

namespace ramp::render {

namespace {

/// Colours of successive trajectories in the path figure (no red: that is the obstacles').
const cv::Scalar kTrajectoryColours[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {189, 103, 148},
                                         {75, 86, 140},  {194, 119, 227}, {34, 170, 170}, {207, 170, 23},
                                         {40, 40, 40},   {120, 120, 0},   {0, 90, 160},   {150, 150, 150}};
constexpr int kColours = sizeof kTrajectoryColours / sizeof kTrajectoryColours[0];

Vec2 robot_at(const sim::Recording& rec, int i) { return {rec.frames[i].bodies[0].pose.x, rec.frames[i].bodies[0].pose.y}; }

}  // namespace

cv::Mat snapshot_strip(const sim::Scenario& scenario, const sim::RunResult& run, const std::vector<double>& times,
                       int panel) {
  const int k = static_cast<int>(times.size());
  cv::Mat strip(panel, std::max(1, k) * panel, CV_8UC3, colour::hud_back);
  if (k == 0 || run.recording.frames.empty()) return strip;
  FramePainter painter(scenario, run, {panel, panel});
  const double end = run.recording.frames.back().t;
  // Paint in time order (the painter extends the driven path incrementally), place by index.
  std::vector<int> order(k);
  for (int i = 0; i < k; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return times[a] < times[b]; });
  cv::Mat frame;
  for (int i : order) {
    const std::string label = std::string("(") + static_cast<char>('a' + i % 26) + ")";
    painter.paint(std::clamp(times[i], 0.0, end), frame, label);
    frame.copyTo(strip(cv::Rect(i * panel, 0, panel, panel)));
  }
  const int sep = std::max(2, panel / 160);  // a dark rule between panels [px]
  for (int i = 1; i < k; ++i)
    strip(cv::Rect(i * panel - sep / 2, 0, sep, panel)).setTo(colour::hud_back);
  return strip;
}

std::vector<PathPiece> path_pieces(const sim::Recording& rec) {
  std::vector<PathPiece> out;
  const int n = static_cast<int>(rec.frames.size());
  for (int i = 0; i < n; ++i) {
    const int si = rec.snapshot_at(rec.frames[i].t + Timeline::kEps);
    const std::uint64_t id = si >= 0 ? rec.snapshots[si].executing.id : 0;
    if (out.empty() || out.back().id != id) out.push_back({i, i + 1, id});
    else out.back().end = i + 1;
  }
  return out;
}

cv::Mat path_figure(const sim::Scenario& scenario, const sim::RunResult& run, int size) {
  const sim::Recording& rec = run.recording;
  FramePainter painter(scenario, run, {size, size});
  cv::Mat img = painter.background().clone();
  const Layout& L = painter.layout();
  const View& v = L.view;
  const Style& st = painter.style();
  img(L.band).setTo(colour::legend_back);
  cv::line(img, L.band.tl(), {L.band.x + L.band.width, L.band.y}, colour::region_border, 1);
  if (rec.frames.empty()) return img;
  const int n = static_cast<int>(rec.frames.size());

  // Obstacles: their paths thin, outlines where they ended.
  for (std::size_t b = 1; b < rec.names.size(); ++b) {
    if (b < rec.is_static.size() && rec.is_static[b]) continue;
    std::vector<Vec2> p;
    for (const auto& f : rec.frames) p.emplace_back(f.bodies[b].pose.x, f.bodies[b].pose.y);
    draw_polyline(img, v, p, 0, p.size(), colour::prediction, st.thin);
    draw_body(img, v, rec.footprints[b], rec.frames.back().bodies[b].pose, cv::Scalar(-1, -1, -1),
              colour::obstacle_outline, st.thin, colour::obstacle_outline, st.thin);
  }

  // The robot's path, one colour per trajectory followed (ids numbered in order of first use).
  const std::vector<PathPiece> pieces = path_pieces(rec);
  std::map<std::uint64_t, int> number;
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.push_back(robot_at(rec, i));
  for (const PathPiece& piece : pieces) {
    const int num = number.emplace(piece.id, static_cast<int>(number.size())).first->second;
    const cv::Scalar& c = kTrajectoryColours[num % kColours];
    draw_polyline(img, v, p, piece.begin > 0 ? piece.begin - 1 : 0, piece.end, c, st.thick);
  }
  draw_body(img, v, rec.footprints[0], rec.frames.front().bodies[0].pose, cv::Scalar(-1, -1, -1),
            colour::robot_outline, st.medium, colour::robot_outline, st.medium);
  draw_body(img, v, rec.footprints[0], rec.frames.back().bodies[0].pose, colour::robot, colour::robot_outline,
            st.medium, colour::heading, st.medium);
  // Each change of trajectory: a ring and the number of the trajectory taken up there.
  const double font = 0.9 * st.font;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Vec2 at = p[pieces[k].begin];
    const int num = number[pieces[k].id];
    if (k > 0) {
      const int r = static_cast<int>(std::lround((4.0 * st.unit + 1.5) * (1 << kShift)));
      cv::circle(img, v.fixed(at), r, colour::region, -1, cv::LINE_AA, kShift);
      cv::circle(img, v.fixed(at), r, colour::text_dark, std::max(1, st.thin), cv::LINE_AA, kShift);
    }
    const cv::Point q = v.pixel(at);
    const std::string s = std::to_string(num + 1);
    const cv::Point o(q.x + static_cast<int>(9 * st.unit) + 2, q.y - static_cast<int>(7 * st.unit) - 2);
    draw_text(img, s, o, font, colour::region, st.font_weight + 3);  // halo
    draw_text(img, s, o, font, kTrajectoryColours[num % kColours] * 0.8, st.font_weight + 1);
  }

  // Heads-up line and legend.
  char outcome[64], buf[200];
  const auto& s = run.summary;
  if (s.outcome == "goal" && s.time_to_goal) std::snprintf(outcome, sizeof outcome, "goal in %.2f s", *s.time_to_goal);
  else std::snprintf(outcome, sizeof outcome, "%s at %.2f s", s.outcome.c_str(), s.sim_time);
  std::snprintf(buf, sizeof buf, "Executed path by trajectory followed: %d trajectories, %d changes   %s   %s",
                static_cast<int>(number.size()), static_cast<int>(pieces.size()) - 1,
                scenario.planner.mode.c_str(), outcome);
  const int pad = std::max(4, L.hud.height / 3);
  const double f = fit_font(buf, st.font, st.font_weight, L.hud.width - 2 * pad);
  const cv::Size ts = text_size(buf, f, st.font_weight);
  draw_text(img, buf, {pad, L.hud.y + (L.hud.height + ts.height) / 2}, f, colour::hud_text, st.font_weight);
  int x = pad;
  const int cy = L.band.y + L.band.height / 2, sw = std::max(10, L.band.height * 3 / 5);
  const double lf = 0.85 * st.font;
  for (int k = 0; k < std::min<int>(number.size(), 12); ++k) {
    cv::line(img, {x, cy}, {x + sw, cy}, kTrajectoryColours[k % kColours], st.thick, cv::LINE_AA);
    x += sw + 4;
    const std::string lbl = std::to_string(k + 1);
    const cv::Size ls = text_size(lbl, lf, 1);
    draw_text(img, lbl, {x, cy + ls.height / 2}, lf, colour::text_dark, 1);
    x += ls.width + 12;
  }
  // The change mark, then what the colours mean.
  const int r = std::max(3, sw / 4);
  cv::circle(img, {x + r, cy}, r, colour::region, -1, cv::LINE_AA);
  cv::circle(img, {x + r, cy}, r, colour::text_dark, 1, cv::LINE_AA);
  x += 2 * r + 6;
  const std::string rest = "change of trajectory;  colours: trajectories in order of use";
  draw_text(img, rest, {x, cy + text_size(rest, lf, 1).height / 2},
            fit_font(rest, lf, 1, std::max(10, L.band.width - x - 8)), colour::text_dark, 1);
  return img;
}

namespace {

/// `bgr` (8-bit BGR) as the bytes of a PNG file, through FFmpeg's PNG encoder (zlib level 6):
/// the video's library, so that the renderer needs no image-file library (OpenCV's pulls in
/// ~80 more shared libraries, 0.1-0.3 s of loading for every `ramp run --video`).
bool encode_png(const cv::Mat& bgr, std::vector<std::uint8_t>& out, std::string& error) {
  const AVCodec* png = avcodec_find_encoder(AV_CODEC_ID_PNG);
  AVCodecContext* c = png ? avcodec_alloc_context3(png) : nullptr;
  AVFrame* f = av_frame_alloc();
  AVPacket* p = av_packet_alloc();
  bool ok = false;
  cv::Mat rgb;
  if (!png) error = "FFmpeg here has no PNG encoder";
  else if (!c || !f || !p) error = "out of memory";
  else {
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    c->width = rgb.cols;
    c->height = rgb.rows;
    c->pix_fmt = AV_PIX_FMT_RGB24;
    c->time_base = {1, 1};
    c->compression_level = 6;
    f->format = AV_PIX_FMT_RGB24;
    f->width = rgb.cols;
    f->height = rgb.rows;
    f->data[0] = rgb.data;
    f->linesize[0] = static_cast<int>(rgb.step[0]);
    ok = avcodec_open2(c, png, nullptr) >= 0 && avcodec_send_frame(c, f) >= 0 && avcodec_send_frame(c, nullptr) >= 0 &&
         avcodec_receive_packet(c, p) >= 0;
    if (ok) out.assign(p->data, p->data + p->size);
    else error = "the PNG encoder failed";
  }
  av_packet_free(&p);
  av_frame_free(&f);
  avcodec_free_context(&c);
  return ok;
}

}  // namespace

bool write_png(const cv::Mat& image, const std::string& path, std::string& error) {
  if (!make_parent_dirs(path, error)) return false;
  std::vector<std::uint8_t> bytes;
  if (!encode_png(image, bytes, error)) return false;
  const std::string tmp = temporary_path(path);
  bool ok;
  {
    std::ofstream out(tmp, std::ios::binary);
    ok = static_cast<bool>(out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())));
    out.close();
    ok = ok && !out.fail();
  }
  if (!ok) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    error = "cannot write " + tmp;
    return false;
  }
  return commit_file(tmp, path, error);
}

bool write_figures(const sim::Scenario& scenario, const sim::RunResult& run, const FigureRequest& r,
                   std::string& error) {
  if (!r.snapshots.empty()) {
    const double end = run.recording.frames.empty() ? 0.0 : run.recording.frames.back().t;
    const std::vector<double> times = r.times.empty() ? even_times(r.count, end) : r.times;
    if (!write_png(snapshot_strip(scenario, run, times, r.size), r.snapshots, error)) {
      error = r.snapshots + ": " + error;
      return false;
    }
  }
  if (!r.path_figure.empty() && !write_png(path_figure(scenario, run, r.size), r.path_figure, error)) {
    error = r.path_figure + ": " + error;
    return false;
  }
  return true;
}

}  // namespace ramp::render
