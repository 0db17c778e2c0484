#include "render/request.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "render/output_file.hpp"

namespace ramp::render {

std::string check_video_options(const VideoOptions& o, int panels) {
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) return "frame rate must be in (0, 1000] frames per second";
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192) return "size must be 16 to 8192 px";
  if (o.width % 2 != 0 || o.height % 2 != 0) return "width and height must be even (H.264 in 4:2:0)";
  if (panels < 1 || panels > 9) return "a video shows 1 to 9 runs side by side";
  if (o.width * panel_columns(panels) > 8192 || o.height * panel_rows(panels) > 8192)
    return "the panels of " + std::to_string(panels) + " runs exceed 8192 px: give a smaller --video-size";
  static const char* presets[] = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                  "medium",    "slow",      "slower",   "veryslow"};
  if (std::find(std::begin(presets), std::end(presets), o.preset) == std::end(presets))
    return "unknown x264 preset '" + o.preset + "' (ultrafast, superfast, veryfast, faster, fast, medium, slow, "
           "slower, veryslow)";
  return "";
}

std::string validate(const FigureRequest& r) {
  if (r.size < 64 || r.size > 4096) return "--figure-size must be 64 to 4096 px";
  if (!r.snapshots.empty()) {
    if (r.count < 1 || r.count > 26)
      return "--snapshots K FILE.png: K must be a whole number from 1 to 26" +
             (r.count >= 0 ? ", got " + std::to_string(r.count) : std::string());
    if (!r.times.empty() && static_cast<int>(r.times.size()) != r.count)
      return "--snapshots K: K is " + std::to_string(r.count) + " but --snapshot-times gives " +
             std::to_string(r.times.size()) + " times";
    for (double t : r.times)
      if (!std::isfinite(t) || t < 0.0) return "--snapshot-times: times must be finite and >= 0 s";
    if (std::string why = check_output_path(r.snapshots, ".png"); !why.empty()) return "--snapshots " + r.snapshots + ": " + why;
  } else if (!r.times.empty()) {
    return "--snapshot-times needs --snapshots K FILE.png";
  }
  if (!r.path_figure.empty())
    if (std::string why = check_output_path(r.path_figure, ".png"); !why.empty())
      return "--path-figure " + r.path_figure + ": " + why;
  return "";
}


std::string outcome_text(const sim::RunSummary& s, bool shorter) {
  char buf[160];
  if (s.outcome == "goal") {
    const double t = s.time_to_goal ? *s.time_to_goal : s.sim_time;
    if (shorter) std::snprintf(buf, sizeof buf, "GOAL %.2f s", t);
    else std::snprintf(buf, sizeof buf, "GOAL reached in %.2f s, path %.2f m, %lld switches", t, s.path_length,
                       static_cast<long long>(s.trajectory_switches));
  } else if (s.outcome == "collision") {
    if (shorter) std::snprintf(buf, sizeof buf, "COLLISION");
    else std::snprintf(buf, sizeof buf, "COLLISION%s%s at %.2f s", s.first_collision_with.empty() ? "" : " with ",
                       s.first_collision_with.c_str(), s.sim_time);
  } else {
    std::string o = s.outcome;
    for (char& c : o) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    std::replace(o.begin(), o.end(), '_', ' ');
    if (shorter) std::snprintf(buf, sizeof buf, "%s", o.c_str());
    else std::snprintf(buf, sizeof buf, "%s at %.2f s", o.c_str(), s.sim_time);
  }
  return buf;
}

}  // namespace ramp::render
