#include "bridge/ros2/ros2_base.hpp"

#include <vector>

#include "bridge/graph_names.hpp"
#include "bridge/odometry_inbox.hpp"
#include "bridge/ros2/dds_entities.hpp"
#include "bridge/ros2/ros2_graph.hpp"
#include "bridge/ros2/ros2_messages.hpp"
#include "bridge/zero_linger.hpp"

namespace ramp::bridge {

using namespace ros2;

class Ros2Base::Impl {
 public:
  explicit Impl(const sim::Scenario& sc)
      : sc_(sc),
        inbox_(sc, system_seconds),
        participant_(make_participant(domain_id_from_env())),
        cmd_frame_(child_frame_of(sc.bridge.odom)),
        cmd_(participant_, command_type(stamped()), dds_topic(sc.bridge.cmd_vel, sc.bridge.node),
             QosProfile::ros_default()) {
    const QosProfile qos = odometry_qos(sc);
    const auto reader = [&](const std::string& topic, DdsReader::OnSample on_sample) {
      readers_.push_back(std::make_unique<DdsReader>(participant_, nav_msgs_msg_dds__Odometry__desc,
                                                     dds_topic(topic, sc.bridge.node), qos, std::move(on_sample)));
    };
    reader(sc.bridge.odom, [this](const void* m) {
      inbox_.robot_message(planar_of(*static_cast<const nav_msgs_msg_dds__Odometry_*>(m)));
    });
    for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
      if (sc.obstacles[i].is_static) continue;
      reader(sc.bridge.obstacle_odom[i], [this, i](const void* m) {
        inbox_.obstacle_message(i, planar_of(*static_cast<const nav_msgs_msg_dds__Odometry_*>(m)));
      });
    }
  }

  ~Impl() {
    linger_zero([this](const Twist& z) { send(z); });
    readers_.clear();  // no callback after this
  }

  void send(const Twist& c) {
    if (stamped()) {
      const auto m = twist_stamped_message(c, system_seconds(), cmd_frame_);
      cmd_.write(&m);
    } else {
      const auto m = twist_message(c);
      cmd_.write(&m);
    }
  }

  OdometrySample robot() const { return inbox_.robot(); }
  void obstacles(std::vector<ObstacleSample>& out) const { inbox_.obstacles(out); }

 private:
  bool stamped() const { return sc_.bridge.cmd_type == sim::BridgeSpec::CmdType::twist_stamped; }

  const sim::Scenario& sc_;
  OdometryInbox inbox_;
  DdsEntity participant_;  // deleted last of the DDS entities: it deletes what is left in it
  std::string cmd_frame_;  ///< header.frame_id of TwistStamped commands: the robot's body frame
  DdsWriter cmd_;
  std::vector<std::unique_ptr<DdsReader>> readers_;
};

Ros2Base::Ros2Base(const sim::Scenario& sc) : impl_(std::make_unique<Impl>(sc)) {}
Ros2Base::~Ros2Base() = default;
void Ros2Base::send(const Twist& cmd) { impl_->send(cmd); }
OdometrySample Ros2Base::robot() const { return impl_->robot(); }
void Ros2Base::obstacles(std::vector<ObstacleSample>& out) const { impl_->obstacles(out); }

}  // namespace ramp::bridge
