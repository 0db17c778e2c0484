// The bytes the bridge puts on the wire over ROS 2 are the bytes ROS 2 puts there for the same
// values: each message is written through the bridge's own DDS writer, taken by a reader as raw
// CDR (what goes into an RTPS DATA submessage, the encapsulation header included), and compared
// byte for byte with what this file computes from the CDR rules and the ROS 2 message
// definitions; and those expected bytes, handed to Cyclone as received data, read back as the
// same values. Rules (XCDR1, the encoding of rmw_cyclonedds_cpp and rmw_fastrtps_cpp for ROS 2's
// final types): a 4-byte encapsulation header 00 01 00 00 (CDR_LE, no options); then each
// primitive little endian at an offset from the end of the header that is a multiple of its
// size (float64 at 8: padding with zeros before it), a string as its uint32 length counting the
// NUL, its bytes and the NUL; structs and arrays add nothing of their own.

#ifdef RAMP_HAVE_ROS2

#include <chrono>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>
#include <dds/ddsi/ddsi_serdata.h>

#include "bridge/graph_names.hpp"
#include "bridge/ros2/dds_entities.hpp"
#include "bridge/ros2/ros2_messages.hpp"
#include "dds_fixture.hpp"

using namespace ramp;
using namespace ramp::bridge;
using namespace ramp::bridge::ros2;
using ramp::test::DdsLoopback;

namespace {

using Bytes = std::vector<std::uint8_t>;

/// A ROS 2 message serialized by the rules above, field by field.
class Cdr {
 public:
  const Bytes& bytes() const { return b_; }
  void u32(std::uint32_t v) {
    align(4);
    for (int i = 0; i < 4; ++i) b_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) {
    align(8);
    std::uint64_t u = 0;
    std::memcpy(&u, &v, 8);
    for (int i = 0; i < 8; ++i) b_.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
  }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    b_.insert(b_.end(), s.begin(), s.end());
    b_.push_back(0);
  }

 private:
  void align(std::size_t n) {
    while ((b_.size() - 4) % n != 0) b_.push_back(0);
  }
  Bytes b_{0x00, 0x01, 0x00, 0x00};
};

// The ROS 2 message definitions, field by field.
struct Time {
  std::int32_t sec;
  std::uint32_t nanosec;
};
void time(Cdr& c, const Time& t) {  // builtin_interfaces/Time: int32 sec, uint32 nanosec
  c.i32(t.sec);
  c.u32(t.nanosec);
}
void header(Cdr& c, const Time& t, const std::string& frame_id) {  // std_msgs/Header: Time stamp, string frame_id
  time(c, t);
  c.str(frame_id);
}
void doubles(Cdr& c, const std::vector<double>& v) {  // float64 fields (Vector3, Point, Quaternion) and arrays
  for (double x : v) c.f64(x);
}
/// geometry_msgs/Twist: Vector3 linear, Vector3 angular.
void twist(Cdr& c, const std::vector<double>& linear, const std::vector<double>& angular) {
  doubles(c, linear);
  doubles(c, angular);
}
/// nav_msgs/Odometry: Header header, string child_frame_id, PoseWithCovariance pose (Pose
/// {Point position, Quaternion orientation}, float64[36] covariance), TwistWithCovariance
/// twist (Twist, float64[36] covariance).
struct Odometry {
  Time stamp;
  std::string frame_id, child_frame_id;
  std::vector<double> position, orientation, pose_covariance, linear, angular, twist_covariance;
};
Bytes odometry(const Odometry& o) {
  Cdr c;
  header(c, o.stamp, o.frame_id);
  c.str(o.child_frame_id);
  doubles(c, o.position);
  doubles(c, o.orientation);
  doubles(c, o.pose_covariance);
  twist(c, o.linear, o.angular);
  doubles(c, o.twist_covariance);
  return c.bytes();
}

std::vector<double> covariance(double first) {
  std::vector<double> v(36);
  for (int i = 0; i < 36; ++i) v[i] = first + 0.5 * i;
  return v;
}

std::string hex(const Bytes& b) {
  std::ostringstream s;
  for (std::size_t i = 0; i < b.size(); ++i)
    s << (i % 16 == 0 ? (i ? "\n" : "") : " ") << std::hex << std::setw(2) << std::setfill('0') << int(b[i]);
  return s.str();
}

/// Where two byte strings first differ (their common length if one is a prefix of the other).
std::size_t first_difference(const Bytes& a, const Bytes& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return i;
}

/// One DDS topic of type `type` with the bridge's writer and a raw reader, in this process's
/// loopback domain.
class RawTopic {
 public:
  explicit RawTopic(const dds_topic_descriptor_t& type)
      : type_(type),
        name_("rt/cdr_test/" + std::to_string(counter()++)),
        participant_(make_participant(DdsLoopback::get().domain())),
        topic_(dds_create_topic(participant_.get(), &type, name_.c_str(), nullptr, nullptr)) {
    REQUIRE(topic_.get() > 0);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    reader_ = DdsEntity(dds_create_reader(participant_.get(), topic_.get(), q, nullptr));
    dds_delete_qos(q);
    REQUIRE(reader_.get() > 0);
    writer_ = std::make_unique<DdsWriter>(participant_, type, name_, QosProfile::ros_default());
  }

  /// The serialized form of `sample` as the bridge writes it and a reader receives it.
  Bytes written(const void* sample) {
    REQUIRE(writer_->write(sample));
    ddsi_serdata* sd = take();
    REQUIRE(sd);
    Bytes b(ddsi_serdata_size(sd));
    ddsi_serdata_to_ser(sd, 0, b.size(), b.data());
    sertype_ = sd->type;  // the topic's, alive as long as it is
    ddsi_serdata_unref(sd);
    return b;
  }

  /// `bytes` as received data of this topic, read into `sample` (which the caller frees).
  void read(const Bytes& bytes, void* sample) {
    REQUIRE(sertype_);  // written() first: it finds the topic's serializer
    ddsrt_iovec_t iov;
    iov.iov_base = const_cast<std::uint8_t*>(bytes.data());
    iov.iov_len = static_cast<decltype(iov.iov_len)>(bytes.size());
    ddsi_serdata* sd = ddsi_serdata_from_ser_iov(sertype_, SDK_DATA, 1, &iov, bytes.size());
    REQUIRE(sd);
    const bool ok = ddsi_serdata_to_sample(sd, sample, nullptr, nullptr);
    ddsi_serdata_unref(sd);
    REQUIRE(ok);
  }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  ddsi_serdata* take() {
    for (int i = 0; i < 500; ++i) {  // local delivery is at once; this only keeps a broken run from hanging
      ddsi_serdata* sd = nullptr;
      dds_sample_info_t info;
      if (dds_takecdr(reader_.get(), &sd, 1, &info, 0) == 1) return sd;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return nullptr;
  }

  const dds_topic_descriptor_t& type_;
  std::string name_;
  DdsEntity participant_;  // the others go first: each deletes its own
  DdsEntity topic_;
  DdsEntity reader_;
  std::unique_ptr<DdsWriter> writer_;
  const ddsi_sertype* sertype_{nullptr};
};

#define CHECK_BYTES(actual, expected)                                                                   \
  do {                                                                                                  \
    INFO("written (" << (actual).size() << " bytes):\n" << hex(actual) << "\nROS 2 (" << (expected).size() \
                     << " bytes):\n" << hex(expected) << "\nfirst difference at byte "                 \
                     << first_difference(actual, expected));                                           \
    CHECK((actual) == (expected));                                                                      \
  } while (false)

}  // namespace

TEST_CASE("ROS 2 CDR: the encoder of this test follows the rules (sizes and padding by hand)", "[bridge][ros2][cdr]") {
  Cdr c;
  c.u32(5);          // at 0
  c.f64(1.0);        // padded to 8
  c.str("ab");       // length at 16, "ab\0" at 20
  c.f64(2.0);        // padded from 23 to 24
  const Bytes& b = c.bytes();
  REQUIRE(b.size() == 4 + 32);
  CHECK(Bytes(b.begin(), b.begin() + 4) == Bytes{0x00, 0x01, 0x00, 0x00});
  CHECK(b[4] == 5);
  CHECK(Bytes(b.begin() + 8, b.begin() + 12) == Bytes{0, 0, 0, 0});      // padding before the float64
  CHECK(Bytes(b.begin() + 12, b.begin() + 20) == Bytes{0, 0, 0, 0, 0, 0, 0xf0, 0x3f});  // 1.0, little endian
  CHECK(b[20] == 3);                                                      // "ab" and the NUL
  CHECK(Bytes(b.begin() + 24, b.begin() + 28) == Bytes{'a', 'b', 0, 0});  // the NUL, then 1 padding byte
}

TEST_CASE("ROS 2 CDR: geometry_msgs/Twist, every field", "[bridge][ros2][cdr]") {
  RawTopic t(geometry_msgs_msg_dds__Twist__desc);
  geometry_msgs_msg_dds__Twist_ m{};
  m.linear = {1.5, -2.25, 3.0};
  m.angular = {0.125, -0.5, 1e-3};
  Cdr c;
  twist(c, {1.5, -2.25, 3.0}, {0.125, -0.5, 1e-3});
  REQUIRE(c.bytes().size() == 4 + 48);
  CHECK_BYTES(t.written(&m), c.bytes());
  geometry_msgs_msg_dds__Twist_ back{};
  t.read(c.bytes(), &back);
  CHECK(back.linear.x == 1.5);
  CHECK(back.linear.y == -2.25);
  CHECK(back.linear.z == 3.0);
  CHECK(back.angular.x == 0.125);
  CHECK(back.angular.y == -0.5);
  CHECK(back.angular.z == 1e-3);
}

TEST_CASE("ROS 2 CDR: the bridge's velocity command as geometry_msgs/Twist", "[bridge][ros2][cdr]") {
  RawTopic t(geometry_msgs_msg_dds__Twist__desc);
  const auto m = twist_message(Twist{0.25, -0.75});
  Cdr c;
  twist(c, {0.25, 0.0, 0.0}, {0.0, 0.0, -0.75});
  CHECK_BYTES(t.written(&m), c.bytes());
  geometry_msgs_msg_dds__Twist_ back{};
  t.read(c.bytes(), &back);
  const Twist cmd = twist_of(back);
  CHECK(cmd.v == 0.25);
  CHECK(cmd.w == -0.75);
}

TEST_CASE("ROS 2 CDR: the bridge's velocity command as geometry_msgs/TwistStamped", "[bridge][ros2][cdr]") {
  RawTopic t(geometry_msgs_msg_dds__TwistStamped__desc);
  const std::string frame = "base_footprint";
  const auto m = twist_stamped_message(Twist{0.3, 0.1}, 1700000000.25, frame);
  Cdr c;
  header(c, {1700000000, 250000000}, frame);  // 8 + 4 + 15 bytes: 5 bytes of padding before the twist
  twist(c, {0.3, 0.0, 0.0}, {0.0, 0.0, 0.1});
  REQUIRE(c.bytes().size() == 4 + 32 + 48);
  CHECK_BYTES(t.written(&m), c.bytes());
  geometry_msgs_msg_dds__TwistStamped_ back{};
  t.read(c.bytes(), &back);
  CHECK(back.header.stamp.sec == 1700000000);
  CHECK(back.header.stamp.nanosec == 250000000u);
  CHECK(std::string(back.header.frame_id) == frame);
  CHECK(twist_of(back.twist).v == 0.3);
  dds_sample_free(&back, &geometry_msgs_msg_dds__TwistStamped__desc, DDS_FREE_CONTENTS);
}

TEST_CASE("ROS 2 CDR: nav_msgs/Odometry, every field, frame ids of three paddings", "[bridge][ros2][cdr]") {
  struct Case {
    std::string frame_id, child_frame_id;
    std::size_t size;  ///< by hand: the header, its frame id, the child frame id, padding, 7 + 36 + 6 + 36 float64
  };
  const std::vector<Case> cases = {
      {"odom", "base_footprint", 4 + 40 + 85 * 8},  // 8+4+5 = 17 -> 20; +4+15 = 39 -> 1 byte of padding
      {"", "", 4 + 24 + 85 * 8},                    // 8+4+1 = 13 -> 16; +4+1 = 21 -> 3 bytes of padding
      {"odo", "abc", 4 + 24 + 85 * 8},              // 8+4+4 = 16; +4+4 = 24: no padding at all
  };
  for (const Case& k : cases) {
    INFO("frame_id '" << k.frame_id << "', child_frame_id '" << k.child_frame_id << "'");
    RawTopic t(nav_msgs_msg_dds__Odometry__desc);
    nav_msgs_msg_dds__Odometry_ m{};
    m.header.stamp = {1712345678, 987654321};
    m.header.frame_id = const_cast<char*>(k.frame_id.c_str());
    m.child_frame_id = const_cast<char*>(k.child_frame_id.c_str());
    m.pose.pose.position = {1.25, -2.5, 0.0625};
    m.pose.pose.orientation = {0.01, -0.02, 0.38268343236508978, 0.92387953251128674};
    const auto pc = covariance(0.5), tc = covariance(-9.0);
    for (int i = 0; i < 36; ++i) {
      m.pose.covariance[i] = pc[i];
      m.twist.covariance[i] = tc[i];
    }
    m.twist.twist.linear = {0.33, -0.01, 0.02};
    m.twist.twist.angular = {-0.03, 0.04, 0.785398};
    const Bytes expected = odometry({{1712345678, 987654321}, k.frame_id, k.child_frame_id, {1.25, -2.5, 0.0625},
                                     {0.01, -0.02, 0.38268343236508978, 0.92387953251128674}, pc, {0.33, -0.01, 0.02},
                                     {-0.03, 0.04, 0.785398}, tc});
    REQUIRE(expected.size() == k.size);
    CHECK_BYTES(t.written(&m), expected);

    nav_msgs_msg_dds__Odometry_ back{};
    t.read(expected, &back);
    CHECK(back.header.stamp.sec == 1712345678);
    CHECK(back.header.stamp.nanosec == 987654321u);
    CHECK(std::string(back.header.frame_id) == k.frame_id);
    CHECK(std::string(back.child_frame_id) == k.child_frame_id);
    CHECK(back.pose.pose.position.y == -2.5);
    CHECK(back.pose.pose.orientation.w == 0.92387953251128674);
    CHECK(back.pose.covariance[35] == pc[35]);
    CHECK(back.twist.twist.angular.z == 0.785398);
    CHECK(back.twist.covariance[0] == tc[0]);
    dds_sample_free(&back, &nav_msgs_msg_dds__Odometry__desc, DDS_FREE_CONTENTS);
  }
}

TEST_CASE("ROS 2 CDR: sim-ros's odometry as nav_msgs/Odometry, and the bridge's reading of it", "[bridge][ros2][cdr]") {
  RawTopic t(nav_msgs_msg_dds__Odometry__desc);
  PlanarOdometry o;
  o.stamp = 1712345678.5;
  o.x = 0.75;
  o.y = -1.5;
  o.q = quaternion_of_yaw(0.5);
  o.v = 0.3;
  o.w = -0.2;
  const std::string frame = frame_of("/ob1/odom"), child = child_frame_of("/ob1/odom");
  const auto m = odometry_message(o, frame, child);
  const std::vector<double> zero36(36, 0.0);
  const Bytes expected = odometry({{1712345678, 500000000}, "ob1/odom", "ob1/base_footprint", {0.75, -1.5, 0.0},
                                   {o.q.x, o.q.y, o.q.z, o.q.w}, zero36, {0.3, 0.0, 0.0}, {0.0, 0.0, -0.2}, zero36});
  REQUIRE(expected.size() == 4 + 48 + 85 * 8);  // 8+4+9 = 21 -> 24; +4+19 = 47 -> 1 byte of padding
  CHECK_BYTES(t.written(&m), expected);

  nav_msgs_msg_dds__Odometry_ back{};
  t.read(expected, &back);
  const PlanarOdometry r = planar_of(back);
  CHECK(r.stamp == 1712345678.5);
  CHECK(r.x == 0.75);
  CHECK(r.y == -1.5);
  CHECK(yaw_of(r.q) == Approx(0.5).margin(1e-12));
  CHECK(r.v == 0.3);
  CHECK(r.w == -0.2);
  dds_sample_free(&back, &nav_msgs_msg_dds__Odometry__desc, DDS_FREE_CONTENTS);
}

#endif  // RAMP_HAVE_ROS2
