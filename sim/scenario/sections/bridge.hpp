#pragma once
// The `bridge:` section's table: topics and rates of `ramp bridge` and `ramp sim-ros`.

#include "sim/scenario/field_reader.hpp"
#include "sim/scenario/key.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim::format {

/// A ROS node name: a letter, then letters, digits and '_'.
inline const TextRule kNodeName{"[A-Za-z][A-Za-z0-9_]*", 256,
                                "is not a ROS node name (a letter first, then letters, digits and '_')",
                                "a letter, then letters, digits, `_`"};
/// A ROS graph name (rosgraph's is_legal_name, and no empty segment): a letter, '/' or '~'
/// first, then letters, digits, '_' and single '/'; not ending in '/' ("/" and "~" alone refused).
inline const TextRule kTopic{"(?:[A-Za-z]|/(?=[A-Za-z0-9_])|~(?=/?[A-Za-z0-9_]))(?:/?[A-Za-z0-9_])*", 256,
                             "is not a ROS topic name (a letter, '/' or '~' first, then letters, digits, '_' and "
                             "single '/', not ending in '/')",
                             "a ROS graph name"};

inline const Names<BridgeSpec::CmdType> kCmdTypes{{"twist", BridgeSpec::CmdType::twist},
                                                  {"twist_stamped", BridgeSpec::CmdType::twist_stamped}};
inline const Names<BridgeSpec::OdomQos> kOdomQos{{"reliable", BridgeSpec::OdomQos::reliable},
                                                 {"sensor_data", BridgeSpec::OdomQos::sensor_data}};
inline const Names<BridgeSpec::OdomOrigin> kOdomOrigins{{"start", BridgeSpec::OdomOrigin::start},
                                                        {"first", BridgeSpec::OdomOrigin::first}};

template <>
struct Table<BridgeSpec> {
  static constexpr const char* name = "bridge";
  static constexpr const char* what = "a map of bridge settings";
  template <class F>
  static void keys(BridgeSpec& b, F&& f) {
    f(Key("node", "", "ROS node name of `ramp bridge`; `ramp sim-ros` runs as `<node>_sim`").must(kNodeName), b.node);
    f(Key("cmd_vel", "",
          "the robot's velocity commands, `geometry_msgs/Twist` or `TwistStamped` (`cmd_type`; `linear.x` [m/s], "
          "`angular.z` [rad/s], body frame)")
          .must(kTopic).type("topic"),
      b.cmd_vel);
    f(Key("odom", "", "the robot's odometry, `nav_msgs/Odometry`").must(kTopic).type("topic"), b.odom);
    f(Key("obstacle_odom", "",
          "obstacle name to the topic of its broadcast `nav_msgs/Odometry`, e.g. `{ob1: /create1/odom}`; an obstacle "
          "left out gets `<name>/odom` (characters other than letters, digits and `_` made `_`, and `obstacle_` in "
          "front of a name that starts with no letter); static obstacles have no topic: the bridge takes them from "
          "the scenario")
          .must(kTopic).shows("`<name>/odom` each"),
      ObstacleTopics{b.obstacle_odom});
    f(Key("command_hz", "Hz", "velocity commands per second, from the planner's tracking controller")
          .between(1.0, 1000.0),
      b.command_hz);
    f(Key("stale_timeout", "s",
          "robot odometry older than this stops the base at once (zero velocity, said on stderr); commands resume "
          "when fresh odometry arrives")
          .between(0.01, 60.0),
      b.stale_timeout);
    f(Key("startup_timeout", "s",
          "how long both commands wait for the ROS master (ROS 1; ROS 2 has none), and `bridge` for the robot's first odometry (and the "
          "obstacles', which it then plans without until they are heard)")
          .between(0.1, 3600.0),
      b.startup_timeout);
    f(Key("odom_origin", "",
          "`start`: each body's odometry frame has its origin at that body's scenario start pose (start or reset the "
          "driver with the base standing there); `first`: each body's first odometry message is taken as its start "
          "pose")
          .called("origin"),
      Choice<BridgeSpec::OdomOrigin>{b.odom_origin, kOdomOrigins});
    f(Key("use_stamps", "",
          "age odometry by its `header.stamp` (`false`: by its arrival, for bases whose clock is not synchronised "
          "with the bridge's machine)"),
      b.use_stamps);
    f(Key("sim_odom_hz", "Hz",
          "at most `sim.physics_hz`, and at least two messages per `stale_timeout`; `sim-ros` publishes each body's "
          "odometry this often")
          .between(1.0, 1000.0),
      b.sim_odom_hz);
    f(Key("sim_command_timeout", "s",
          "`sim-ros` stops the robot when its last command is older than this, as a base's own watchdog does (`0`: "
          "never)")
          .between(0.0, 60.0),
      b.sim_command_timeout);
    f(Key("cmd_type", "",
          "the message type on `cmd_vel`: `twist` (`geometry_msgs/Twist`) or `twist_stamped` "
          "(`geometry_msgs/TwistStamped`, stamped when sent, `header.frame_id` the robot's body frame, e.g. "
          "`base_footprint`; for drivers that take only stamped commands, as ROS 2 Jazzy's `diff_drive_controller`); "
          "`twist_stamped` needs `--ros 2`")
          .called("type"),
      Choice<BridgeSpec::CmdType>{b.cmd_type, kCmdTypes});
    f(Key("odom_qos", "",
          "`--ros 2` only (ROS 1 has no QoS): the QoS of every odometry subscription, and of `sim-ros`'s odometry. "
          "`reliable`: ROS 2's default profile (reliable, volatile, keep last 10); `sensor_data`: ROS 2's "
          "sensor-data profile (best effort, volatile, keep last 5), what an iRobot Create 3 publishes `/odom` with. "
          "A best-effort subscription hears reliable publishers too; a reliable one does not hear best-effort "
          "publishers")
          .called("QoS"),
      Choice<BridgeSpec::OdomQos>{b.odom_qos, kOdomQos});
  }
};

/// The default odometry topic of an obstacle: "<name>/odom", with characters that ROS names
/// do not allow replaced by '_' and "obstacle_" in front of a name that starts with no letter.
std::string default_obstacle_topic(const std::string& name);

/// The bridge block of `top`; without one, the defaults. Topics are checked to be distinct
/// either way, defaults included (each obstacle's default is reported at its name).
void read_bridge(Checker& c, const Field& top, Scenario& s);

}  // namespace ramp::sim::format
