#pragma once
// The DDS side of the bridge's ROS 2 tests: discovery confined to this machine's loopback and
// to a domain of this test process's own, and a participant of the test's own to watch the
// commands the bridge writes. Made on first use: a Cyclone DDS configuration in a temporary
// folder (only the 127.0.0.1 interface, multicast off, unicast discovery of peers at
// 127.0.0.1) set as this process's CYCLONEDDS_URI and handed to the children with
// ROS_DOMAIN_ID; a domain is this process's if no participant holds its first discovery port.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bridge/ros2/dds_entities.hpp"
#include "bridge/ros2/ros2_messages.hpp"
#include "command_log.hpp"

namespace ramp::test {

class DdsLoopback {
 public:
  static DdsLoopback& get() {
    static DdsLoopback d;
    return d;
  }

  /// This process's domain, and a second one of its own (nobody there).
  int domain() const { return domain_; }
  int spare_domain() const { return spare_; }

  /// CYCLONEDDS_URI and ROS_DOMAIN_ID (`domain`, by default this process's) for a child.
  std::vector<std::string> env(int domain = -1) const {
    return {"CYCLONEDDS_URI=" + uri_, "ROS_DOMAIN_ID=" + std::to_string(domain < 0 ? domain_ : domain)};
  }
  const std::filesystem::path& config() const { return file_; }

  DdsLoopback(const DdsLoopback&) = delete;
  DdsLoopback& operator=(const DdsLoopback&) = delete;

 private:
  DdsLoopback() {
    dir_ = std::filesystem::temp_directory_path() / ("ramp-dds-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    file_ = dir_ / "cyclonedds.xml";
    std::ofstream(file_) << "<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
                            "  <Domain id=\"any\">\n"
                            "    <General>\n"
                            "      <Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>\n"
                            "      <AllowMulticast>false</AllowMulticast>\n"
                            "    </General>\n"
                            "    <Discovery>\n"
                            "      <ParticipantIndex>auto</ParticipantIndex>\n"
                            "      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>\n"
                            "      <Peers><Peer address=\"127.0.0.1\"/></Peers>\n"
                            "    </Discovery>\n"
                            "  </Domain>\n"
                            "</CycloneDDS>\n";
    uri_ = "file://" + file_.string();
    ::setenv("CYCLONEDDS_URI", uri_.c_str(), 1);  // before this process's first participant
    domain_ = free_domain(1 + ::getpid() % 200, -1);
    spare_ = free_domain(domain_ + 1, domain_);
  }
  ~DdsLoopback() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  /// True if UDP port `port` on 127.0.0.1 can be bound (no participant of that domain holds it).
  static bool udp_free(int port) {
    const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<uint16_t>(port));
    const bool ok = ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(s);
    return ok;
  }
  /// The first domain from `from` on (1 to 229, wrapping) whose participant index 0 discovery
  /// port (7410 + 250 d, the DDSI port mapping) is free, other than `not_this`.
  static int free_domain(int from, int not_this) {
    for (int k = 0; k < 229; ++k) {
      const int d = 1 + (from - 1 + k) % 229;
      if (d != not_this && udp_free(7410 + 250 * d)) return d;
    }
    return from;
  }

  std::filesystem::path dir_, file_;
  std::string uri_;
  int domain_{0}, spare_{0};
};

/// The commands written on a ROS topic (Twist, or TwistStamped if `stamped`), as this process's
/// own participant in `domain` (by default the test's) receives them.
class DdsCommandWatch : public CommandLog {
 public:
  explicit DdsCommandWatch(const std::string& topic, bool stamped = false, int domain = -1)
      : participant_(bridge::ros2::make_participant(domain < 0 ? DdsLoopback::get().domain() : domain)),
        reader_(participant_, bridge::ros2::command_type(stamped), "rt" + topic,
                bridge::ros2::QosProfile::ros_default(),
                [this, stamped](const void* m) { add(bridge::ros2::command_of(m, stamped)); }) {}

 private:
  bridge::ros2::DdsEntity participant_;  // deleted after the reader
  bridge::ros2::DdsReader reader_;
};

}  // namespace ramp::test
