#pragma once
// The ROS side of the bridge's integration tests: one roscore per test process on a free
// loopback port, with ROS_HOME and ROS_LOG_DIR in a temporary folder (started at first use,
// stopped when the test run ends, or by the kernel if the test process dies), and this
// process's own roscpp node to watch the commands the bridge publishes.

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include <catch2/catch.hpp>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>

#include "bridge/base.hpp"
#include "child_process.hpp"
#include "command_log.hpp"

namespace ramp::test {

/// The full path of `name` on $PATH, or "".
inline std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((d + "/" + name).c_str(), X_OK) == 0) return d + "/" + name;
  return "";
}

/// A TCP port on 127.0.0.1 that was free a moment ago.
inline int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 0;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

inline bool accepts(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

/// SIGKILL every process of this user whose environment holds `marker` ("KEY=VALUE"): what a
/// roscore leaves behind if it could not stop its own children (they run in sessions of their own).
inline void kill_marked(const std::string& marker) {
  DIR* d = ::opendir("/proc");
  if (!d) return;
  while (dirent* e = ::readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0 || pid == ::getpid()) continue;
    std::ifstream in("/proc/" + std::string(e->d_name) + "/environ", std::ios::binary);
    std::string env((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::stringstream vars(env);
    for (std::string v; std::getline(vars, v, '\0');)
      if (v == marker) {
        ::kill(pid, SIGKILL);
        break;
      }
  }
  ::closedir(d);
}

class RosCore {
 public:
  /// The process's roscore, started on first use; nullptr (with why()) if roscore is not installed.
  static RosCore* get() {
    static std::once_flag once;
    std::call_once(once, [] {
      if (on_path("roscore").empty()) return;
      instance().start();
    });
    return instance().core_ ? &instance() : nullptr;
  }
  static std::string why_absent() { return "roscore is not on PATH (install ros-core): ROS integration tests skipped"; }

  /// ROS_MASTER_URI, ROS_IP, ROS_HOME, ROS_LOG_DIR for the children.
  const std::vector<std::string>& env() const { return env_; }
  const std::filesystem::path& dir() const { return dir_; }

  /// Stop the test's node and roscore; called when the test run ends.
  static void shutdown() {
    RosCore& r = instance();
    if (ros::isStarted()) {
      r.spinner_.reset();
      ros::shutdown();
    }
    if (r.core_) {
      r.core_->stop(15.0);  // SIGINT: roslaunch stops rosmaster and rosout itself
      r.core_.reset();
      kill_marked("ROS_LOG_DIR=" + (r.dir_ / "log").string());
    }
    std::error_code ec;
    if (!r.dir_.empty()) std::filesystem::remove_all(r.dir_, ec);
  }

 private:
  static RosCore& instance() {
    static RosCore r;
    return r;
  }

  void start() {
    dir_ = std::filesystem::temp_directory_path() / ("ramp-ros-test-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "log");
    for (int attempt = 0; attempt < 3 && !core_; ++attempt) {
      const int port = free_port();
      const std::string uri = "http://127.0.0.1:" + std::to_string(port);
      env_ = {"ROS_MASTER_URI=" + uri, "ROS_IP=127.0.0.1", "ROS_HOSTNAME=127.0.0.1", "ROS_HOME=" + dir_.string(),
              "ROS_LOG_DIR=" + (dir_ / "log").string()};
      // SIGINT stops roscore cleanly, also if this process dies (its children live in sessions of their own).
      auto core = std::make_unique<Child>(std::vector<std::string>{on_path("roscore"), "-p", std::to_string(port)},
                                          env_, (dir_ / "roscore.out").string(), (dir_ / "roscore.err").string(),
                                          SIGINT, SIGINT);
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      while (core->running() && !accepts(port) && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (!core->running() || !accepts(port)) continue;  // the port was taken meanwhile, or too slow: again
      core_ = std::move(core);
      uri_ = uri;
    }
    if (!core_) return;
    // This process's node, to watch topics.
    ros::M_string remap{{"__master", uri_}, {"__ip", "127.0.0.1"}};
    ros::init(remap, "ramp_test_watch", ros::init_options::NoSigintHandler | ros::init_options::AnonymousName |
                                            ros::init_options::NoRosout);
    ros::start();
    spinner_ = std::make_unique<ros::AsyncSpinner>(1);
    spinner_->start();
  }

  std::filesystem::path dir_;
  std::vector<std::string> env_;
  std::string uri_;
  std::unique_ptr<Child> core_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

/// Stops the test's roscore when the test run ends, also after failures (register it once:
/// CATCH_REGISTER_LISTENER(ramp::test::RosCoreCleanup)).
struct RosCoreCleanup : Catch::TestEventListenerBase {
  using TestEventListenerBase::TestEventListenerBase;
  void testRunEnded(const Catch::TestRunStats& stats) override {
    RosCore::shutdown();
    TestEventListenerBase::testRunEnded(stats);
  }
};

/// The commands published on a topic, as this process's node receives them.
class CommandWatch : public CommandLog {
 public:
  explicit CommandWatch(const std::string& topic) {
    ros::NodeHandle nh;
    sub_ = nh.subscribe<geometry_msgs::Twist>(
        topic, 100, [this](const geometry_msgs::TwistConstPtr& m) { add(Twist{m->linear.x, m->angular.z}); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  }
  ~CommandWatch() { sub_.shutdown(); }

 private:
  ros::Subscriber sub_;
};

}  // namespace ramp::test
