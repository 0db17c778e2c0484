// `ramp run --video / --snapshots / --path-figure` through the binary: the file is H.264 in
// MP4 of the requested size with duration x fps frames, the robot is drawn where its recorded
// pose projects, the run is the same with and without video, and bad names write nothing.

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "render/layout.hpp"
#include "render/style.hpp"
#include "render/timeline.hpp"
#include "sim/scenario/scenario_loader.hpp"

namespace fs = std::filesystem;
using namespace ramp;

namespace {

const char* const kScenario = "scenarios/empty.yaml";
const std::vector<std::string> kOverrides{"duration=3.7", "planner.mode=direct"};
constexpr int kSize = 640;    ///< requested video size [px]
constexpr double kFps = 30.0;

std::string binary() {
  const char* e = std::getenv("RAMP_BINARY");
  return e && *e ? e : RAMP_BINARY;
}

/// A fresh folder under /tmp, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    char name[] = "/tmp/ramp_render_test_XXXXXX";
    REQUIRE(::mkdtemp(name) != nullptr);
    path = name;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

/// Exit code of `ramp ARGS`; its output goes to `log`.
int run_ramp(const std::string& args, const std::string& log) {
  const std::string cmd = binary() + " " + args + " > '" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// key=value lines of ffprobe about the video stream and the container.
std::map<std::string, std::string> ffprobe(const std::string& path) {
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames:format=format_name:format_tags=major_brand "
      "-of default=noprint_wrappers=1 '" + path + "' 2>&1";
  std::map<std::string, std::string> out;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char line[512];
  while (std::fgets(line, sizeof line, p)) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const auto eq = s.find('=');
    if (eq != std::string::npos) out[s.substr(0, eq)] = s.substr(eq + 1);
  }
  ::pclose(p);
  return out;
}

struct Pose2 {
  double t, x, y;
};

/// The robot's rows of a trace CSV.
std::vector<Pose2> robot_trace(const std::string& path) {
  std::vector<Pose2> out;
  std::istringstream in(read(path));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, body, x, y;
    std::getline(row, t, ',');
    std::getline(row, body, ',');
    std::getline(row, x, ',');
    std::getline(row, y, ',');
    if (body == "robot") out.push_back({std::stod(t), std::stod(x), std::stod(y)});
  }
  return out;
}

/// The robot's recorded position at sim time t: the last row at or before it.
Vec2 robot_at(const std::vector<Pose2>& trace, double t) {
  Vec2 p(trace.front().x, trace.front().y);
  for (const auto& r : trace) {
    if (r.t > t + 1e-6) break;
    p = Vec2(r.x, r.y);
  }
  return p;
}

/// Mean colour of the 3x3 pixels around p.
cv::Scalar patch(const cv::Mat& img, cv::Point p) { return cv::mean(img(cv::Rect(p.x - 1, p.y - 1, 3, 3))); }

bool near(const cv::Scalar& a, const cv::Scalar& b, double tol) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(a[c] - b[c]) > tol) return false;
  return true;
}

/// One run with --video and --trace, shared by the tests below.
struct VideoRun {
  TempDir dir;
  int exit_code{-1};
  std::string video, trace, summary;
  VideoRun() {
    video = dir / "movie/out.mp4";  // a folder that does not exist yet
    trace = dir / "trace.csv";
    summary = dir / "out/summary.json";
    std::string args = std::string("run ") + kScenario + " --mode direct --set duration=3.7 --out " + (dir / "out") +
                       " --video " + video + " --video-size " + std::to_string(kSize) + " --trace " + trace;
    exit_code = run_ramp(args, dir / "log.txt");
  }
};

const VideoRun& video_run() {
  static VideoRun run;
  return run;
}

}  // namespace

TEST_CASE("video option: H.264 in MP4 of the requested size with duration x fps frames", "[render][cli]") {
  const VideoRun& r = video_run();
  INFO(read(r.dir / "log.txt"));
  REQUIRE(r.exit_code == 3);  // a timeout: outputs are written
  REQUIRE(fs::exists(r.video));
  const auto summary = nlohmann::json::parse(read(r.summary));
  const double duration = summary["sim_time"].is_number() ? summary["sim_time"].get<double>() : 3.7;
  const auto probe = ffprobe(r.video);
  CHECK(probe.at("codec_name") == "h264");
  CHECK(probe.at("format_name").find("mp4") != std::string::npos);
  CHECK((probe.at("TAG:major_brand") == "isom" || probe.at("TAG:major_brand") == "mp42"));
  CHECK(probe.at("width") == std::to_string(kSize));
  CHECK(probe.at("height") == std::to_string(kSize));
  const int frames = std::stoi(probe.at("nb_read_frames"));
  CHECK(std::abs(frames - std::lround(duration * kFps)) <= 1);
  // Nothing but the video is left in its folder (no temporary file).
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(r.video).parent_path())) files += e.is_regular_file();
  CHECK(files == 1);
}

TEST_CASE("video option: the robot is drawn where its recorded pose projects at the start and late", "[render][cli]") {
  const VideoRun& r = video_run();
  REQUIRE(fs::exists(r.video));
  const auto loaded = sim::load_scenario_file(kScenario, kOverrides);
  REQUIRE(loaded.scenario.has_value());
  const render::View view = render::make_layout(*loaded.scenario, {kSize, kSize}).view;
  const auto trace = robot_trace(r.trace);
  REQUIRE(trace.size() > 100);
  const double duration = trace.back().t;

  cv::VideoCapture cap(r.video, cv::CAP_FFMPEG);
  REQUIRE(cap.isOpened());
  std::vector<cv::Mat> frames;
  for (cv::Mat f; cap.read(f);) frames.push_back(f.clone());
  const int n = static_cast<int>(frames.size());
  REQUIRE(n == render::frame_count(duration, kFps));
  REQUIRE(frames[0].size() == cv::Size(kSize, kSize));

  const Vec2 start = robot_at(trace, 0.0);
  for (int k : {0, n / 2, n - 1}) {
    const double t = render::frame_time(k, n, duration, kFps);
    const Vec2 p = robot_at(trace, t);
    INFO("frame " << k << " at t = " << t << " s, robot at (" << p.x() << ", " << p.y() << ")");
    CHECK(near(patch(frames[k], view.pixel(p)), render::colour::robot, 30));
  }
  // Late, the robot has left its start: its colour is gone from there.
  REQUIRE((robot_at(trace, duration) - start).norm() > 0.5);
  CHECK_FALSE(near(patch(frames[n - 1], view.pixel(start)), render::colour::robot, 30));
}

TEST_CASE("video option: the run is unchanged with the same trace_hash without it", "[render][cli]") {
  const VideoRun& r = video_run();
  TempDir dir;
  const int rc = run_ramp(std::string("run ") + kScenario + " --mode direct --set duration=3.7 --out " + (dir / "out"),
                      dir / "log.txt");
  REQUIRE(rc == 3);
  const auto with = nlohmann::json::parse(read(r.summary));
  const auto without = nlohmann::json::parse(read(dir / "out/summary.json"));
  CHECK(with.at("trace_hash") == without.at("trace_hash"));
}

TEST_CASE("video option: a hybrid run with planner snapshots has the same trace_hash without them", "[render][cli]") {
  TempDir dir;
  const std::string base = "run scenarios/paper-three-dynamic.yaml --set duration=5 --out ";
  const int with = run_ramp(base + (dir / "a") + " --video " + (dir / "a.mp4") + " --video-size 128", dir / "a.txt");
  const int without = run_ramp(base + (dir / "b"), dir / "b.txt");
  INFO(read(dir / "a.txt") << read(dir / "b.txt"));
  REQUIRE(with == without);
  REQUIRE(fs::exists(dir / "a.mp4"));
  CHECK(nlohmann::json::parse(read(dir / "a/summary.json")).at("trace_hash") ==
        nlohmann::json::parse(read(dir / "b/summary.json")).at("trace_hash"));
}

TEST_CASE("bad video or figure values exit 2 and write nothing", "[render][cli]") {
  TempDir dir;
  const fs::path logs = fs::temp_directory_path() / ("ramp_render_logs_" + std::to_string(::getpid()));
  fs::create_directories(logs);
  { std::ofstream(dir / "a_file") << "x"; }
  const std::string base = std::string("run ") + kScenario + " --mode direct --set duration=1 --out " + (dir / "out");
  const std::vector<std::string> bad{
      " --video " + (dir / "out.avi"),
      " --video " + (dir / "a_file/out.mp4"),  // its folder is a file
      " --video " + (dir / "v.mp4") + " --video-size 481",  // odd size: not H.264 4:2:0
      " --snapshots 0 " + (dir / "s.png"),
      " --snapshots x " + (dir / "s.png"),
      " --snapshots 3 " + (dir / "s.jpg"),
      " --snapshots 2 " + (dir / "s.png") + " --snapshot-times 1,2,3",
      " --snapshot-times 1,2",
      " --path-figure " + (dir / "f.mp4"),
      " --path-figure " + (dir / "a_file/f.png"),
      " --snapshots 2 " + (dir / "s.png") + " --figure-size 10",
  };
  int i = 0;
  for (const auto& extra : bad) {
    const std::string log = (logs / ("bad" + std::to_string(i++) + ".txt")).string();
    INFO("ramp " << base << extra << "\n" << read(log));
    CHECK(run_ramp(base + extra, log) == 2);
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir.path)) left.push_back(e.path().filename().string());
    CHECK(left == std::vector<std::string>{"a_file"});
  }
  fs::remove_all(logs);
}

TEST_CASE("snapshots and path figure options write PNGs of the expected size", "[render][cli]") {
  TempDir dir;
  const std::string base = std::string("run ") + kScenario + " --mode direct --set duration=2 --out " + (dir / "out") +
                           " --figure-size 200";
  REQUIRE(run_ramp(base + " --snapshots 3 " + (dir / "figs/s.png") + " --path-figure " + (dir / "f.png"),
               dir / "log1.txt") == 3);
  const cv::Mat strip = cv::imread(dir / "figs/s.png");
  CHECK(strip.size() == cv::Size(600, 200));
  const cv::Mat fig = cv::imread(dir / "f.png");
  CHECK(fig.size() == cv::Size(200, 200));
  REQUIRE(run_ramp(base + " --snapshots 2 " + (dir / "t.png") + " --snapshot-times 0.5,1.5", dir / "log2.txt") == 3);
  CHECK(cv::imread(dir / "t.png").size() == cv::Size(400, 200));
}

TEST_CASE("comparison video: the listed planners on one seed side by side, each run as it is alone",
          "[render][cli][compare]") {
  TempDir dir;
  const std::string common = "run scenarios/paper-three-dynamic.yaml --seed 3 --set duration=6";
  const int rc = run_ramp(common + " --mode hybrid,direct --out " + (dir / "cmp") + " --video " + (dir / "cmp.mp4") +
                              " --video-size 320",
                          dir / "log.txt");
  INFO(read(dir / "log.txt"));
  REQUIRE((rc == 0 || rc == 3));
  double longest = 0.0;
  for (const std::string mode : {"hybrid", "direct"}) {
    // Each planner's summary in its own folder, the same run as without the video.
    const auto with = nlohmann::json::parse(read(dir / ("cmp/" + mode + "/summary.json")));
    CHECK(with.at("mode") == mode);
    longest = std::max(longest, with.at("sim_time").get<double>());
    REQUIRE(run_ramp(common + " --mode " + mode + " --out " + (dir / mode), dir / (mode + ".txt")) == rc);
    const auto alone = nlohmann::json::parse(read(dir / (mode + "/summary.json")));
    CHECK(with.at("trace_hash") == alone.at("trace_hash"));
  }
  const auto probe = ffprobe(dir / "cmp.mp4");
  CHECK(probe.at("codec_name") == "h264");
  CHECK(probe.at("width") == "640");  // two panels of 320 px
  CHECK(probe.at("height") == "320");
  CHECK(std::abs(std::stoi(probe.at("nb_read_frames")) - std::lround(longest * kFps)) <= 1);
}

TEST_CASE("comparison video: a list of modes needs --video, names known planners once", "[render][cli][compare]") {
  TempDir dir;
  const std::string base = std::string("run ") + kScenario + " --set duration=1 --out " + (dir / "out");
  for (const std::string& extra : std::vector<std::string>{" --mode hybrid,direct", " --mode hybrid,hybrid --video " + (dir / "v.mp4"),
                                  " --mode hybrid,nosuch --video " + (dir / "v.mp4"),
                                  " --mode hybrid,direct --video " + (dir / "v.mp4") + " --trace " + (dir / "t.csv")}) {
    INFO(extra);
    CHECK(run_ramp(base + extra, dir / "log.txt") == 2);
    CHECK_FALSE(fs::exists(dir / "out"));
    CHECK_FALSE(fs::exists(dir / "v.mp4"));
  }
  CHECK(read(dir / "log.txt").find("needs --video") == std::string::npos);  // the last: only --video is allowed
  run_ramp(base + " --mode hybrid,nosuch --video " + (dir / "v.mp4"), dir / "log.txt");
  CHECK(read(dir / "log.txt").find("known: hybrid, holonomic, direct, ompl, oracle, dwa") != std::string::npos);
}
