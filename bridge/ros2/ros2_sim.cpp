#include "bridge/ros2/ros2_sim.hpp"

#include <memory>
#include <string>
#include <vector>

#include "bridge/graph_names.hpp"
#include "bridge/ros2/dds_entities.hpp"
#include "bridge/ros2/ros2_graph.hpp"
#include "bridge/ros2/ros2_messages.hpp"
#include "bridge/sim_ros_world.hpp"

namespace ramp::bridge {

using namespace ros2;

namespace {

/// One body's odometry topic.
struct OdomOut {
  std::unique_ptr<DdsWriter> writer;  // null for a static obstacle
  std::string frame_id, child_frame_id;

  void publish(const PlanarOdometry& o) const {
    const auto m = odometry_message(o, frame_id, child_frame_id);
    writer->write(&m);
  }
};

}  // namespace

sim::RunSummary run_sim_ros2(const sim::Scenario& sc, StopFlag& stop, const Say& say) {
  const std::string node = sc.bridge.node + "_sim";
  const DdsEntity participant = make_participant(domain_id_from_env());
  SimRosWorld world(sc, say);
  const QosProfile qos = odometry_qos(sc);

  const auto out = [&](const std::string& topic) {
    auto writer = std::make_unique<DdsWriter>(participant, nav_msgs_msg_dds__Odometry__desc, dds_topic(topic, node), qos);
    return OdomOut{std::move(writer), frame_of(topic), child_frame_of(topic)};
  };
  const OdomOut robot = out(sc.bridge.odom);
  std::vector<OdomOut> obstacles;  // one per scenario obstacle
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i)
    obstacles.push_back(sc.obstacles[i].is_static ? OdomOut{} : out(sc.bridge.obstacle_odom[i]));

  const bool stamped = sc.bridge.cmd_type == sim::BridgeSpec::CmdType::twist_stamped;
  const DdsReader commands(participant, command_type(stamped), dds_topic(sc.bridge.cmd_vel, node),
                           QosProfile::ros_default(), [&](const void* m) {
                             const Twist c = command_of(m, stamped);
                             world.command(c.v, c.w);
                           });

  return world.run(stop, system_seconds, [&](const SimRosWorld::Body& b, const PlanarOdometry& o) {
    (b.robot ? robot : obstacles[b.index]).publish(o);
  });
}

}  // namespace ramp::bridge
