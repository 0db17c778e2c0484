#include "render/video.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>


#include "render/frame_painter.hpp"
#include "render/mp4_encoder.hpp"
#include "render/output_file.hpp"
#include "render/timeline.hpp"

namespace ramp::render {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kBuffers = 3;  ///< frames in flight between the drawing thread and the encoder

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Frames handed from the drawing thread to the encoder through a few reused buffers.
struct Handoff {
  std::mutex m;
  std::condition_variable cv;
  std::deque<int> free, ready;
  bool stop{false};    ///< the encoder gave up
  bool failed{false};  ///< drawing failed
  std::string error;
};

}  // namespace

bool write_video(const std::vector<VideoPanel>& panels, const std::string& path, const VideoOptions& options,
                 std::string& error, VideoStats* stats) {
  const auto wall0 = Clock::now();
  const int count = static_cast<int>(panels.size());
  if (std::string why = check_video_options(options, count); !why.empty()) {
    error = why;
    return false;
  }
  double duration = 0.0;
  for (const VideoPanel& p : panels) {
    if (!p.scenario || !p.run || p.run->recording.frames.empty()) {
      error = "a recording has no frames";
      return false;
    }
    duration = std::max(duration, p.run->recording.frames.back().t);
  }
  if (!make_parent_dirs(path, error)) return false;
  const std::string tmp = temporary_path(path);
  const cv::Size panel(options.width, options.height);
  const int cols = panel_columns(count), rows = panel_rows(count);

  EncoderOptions eo;
  eo.width = panel.width * cols;
  eo.height = panel.height * rows;
  eo.fps = options.fps;
  eo.preset = options.preset;
  Mp4Encoder encoder;
  const auto fail = [&](const std::string& why) {
    error = why;
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return false;
  };
  if (!encoder.open(tmp, eo, error)) return fail(error);

  const int n = frame_count(duration, options.fps);
  std::vector<FramePainter> painters;
  std::vector<cv::Rect> cells;
  painters.reserve(panels.size());
  for (int i = 0; i < count; ++i) {
    painters.emplace_back(*panels[i].scenario, *panels[i].run, panel);
    cells.emplace_back((i % cols) * panel.width, (i / cols) * panel.height, panel.width, panel.height);
  }
  std::vector<cv::Mat> buffers(kBuffers);
  for (cv::Mat& b : buffers) b = cv::Mat(eo.height, eo.width, CV_8UC3, cv::Scalar(255, 255, 255));
  Handoff h;
  for (int i = 0; i < kBuffers; ++i) h.free.push_back(i);
  double draw_s = 0.0, encode_s = 0.0;

  std::thread drawing([&] {
    for (int k = 0; k < n; ++k) {
      int slot;
      {
        std::unique_lock<std::mutex> lk(h.m);
        h.cv.wait(lk, [&] { return !h.free.empty() || h.stop; });
        if (h.stop) return;
        slot = h.free.front();
        h.free.pop_front();
      }
      const auto t0 = Clock::now();
      try {
        const double t = frame_time(k, n, duration, options.fps);
        for (int i = 0; i < count; ++i) {
          cv::Mat cell = buffers[slot](cells[i]);
          painters[i].paint(t, cell, panels[i].label);
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lk(h.m);
        h.failed = true;
        h.error = std::string("drawing frame ") + std::to_string(k) + ": " + e.what();
        h.cv.notify_all();
        return;
      }
      draw_s += since(t0);
      {
        std::lock_guard<std::mutex> lk(h.m);
        h.ready.push_back(slot);
      }
      h.cv.notify_all();
    }
  });

  bool ok = true;
  for (int k = 0; k < n && ok; ++k) {
    int slot = -1;
    {
      std::unique_lock<std::mutex> lk(h.m);
      h.cv.wait(lk, [&] { return !h.ready.empty() || h.failed; });
      if (h.ready.empty()) {
        ok = false;
        error = h.error;
        break;
      }
      slot = h.ready.front();
      h.ready.pop_front();
    }
    const auto t0 = Clock::now();
    ok = encoder.write(buffers[slot], error);
    encode_s += since(t0);
    {
      std::lock_guard<std::mutex> lk(h.m);
      h.free.push_back(slot);
      if (!ok) h.stop = true;
    }
    h.cv.notify_all();
  }
  drawing.join();
  const auto t0 = Clock::now();
  std::string close_error;
  const bool closed = encoder.close(close_error);  // flushes the encoder and writes the MP4 index
  encode_s += since(t0);
  if (ok && !closed) {
    ok = false;
    error = close_error;
  }
  std::error_code ec;
  if (ok && std::filesystem::file_size(tmp, ec) == 0) {
    ok = false;
    error = "the encoder wrote nothing";
  }
  if (!ok) return fail(error);
  if (!commit_file(tmp, path, error)) return false;
  if (stats) *stats = VideoStats{n, draw_s, encode_s, since(wall0)};
  return true;
}

}  // namespace ramp::render
