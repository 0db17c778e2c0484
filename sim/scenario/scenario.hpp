#pragma once
// A scenario as plain structs: the contract of ../SCENARIO_FORMAT.md, every unit named.
// Filled by load_scenario() (scenario_loader.hpp), which applies the defaults given here.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "planner/planner_params.hpp"
#include "planner/types.hpp"

namespace ramp::sim {

/// Where a value came from in its file, for messages after loading (1-based; 0 = unknown).
struct SourceMark {
  int line{0};
  int column{0};
};

struct Shape {
  enum class Kind { octagon, circle, box, polygon };
  Kind kind{Kind::octagon};
  double radius{0.2};               ///< octagon circumradius or circle radius [m]
  std::array<double, 2> box{0, 0};  ///< box width, height [m]
  std::vector<Vec2> polygon;        ///< convex, counter-clockwise, body frame [m]

  /// Vertices in the body frame (octagon: 8 vertices at 22.5 + k*45 degrees; box: 4);
  /// empty for a circle.
  std::vector<Vec2> vertices() const;
  /// The footprint the planner sees (vertices and circumradius).
  Footprint footprint() const;
};

struct MotionError {
  std::array<double, 2> wheel_bias{1.0, 1.0};  ///< gain of left, right wheel: achieved = commanded x gain
  double wheel_noise{0.0};                      ///< std dev of a relative error of each wheel's speed
  double period{0.5};                           ///< time between redraws of the wheel noise [s]
  std::array<double, 2> odometry{0.0, 0.0};     ///< std dev of position error per metre [m/m], heading per radian [rad/rad]
};

struct RobotSpec {
  Shape shape;                   ///< default {octagon: 0.2}
  Pose start;
  Vec2 goal{0.0, 0.0};           ///< [m]
  bool has_goal_theta{false};    ///< goal given as a pose
  double goal_theta{0.0};        ///< soft preference [rad]
  double goal_tolerance{0.2};    ///< [m]
  Limits limits;
  double wheel_base{0.23};       ///< distance between the drive wheels [m]
  MotionError motion_error;
};

/// One step of an obstacle script.
struct ScriptStep {
  enum class Kind { wait, straight, turn, arc, s_motion, go_to, stop };
  Kind kind{Kind::wait};
  double time{0.0};                        ///< duration [s]; +inf for `stop: forever`
  double speed{0.0};                       ///< straight, arc, goto [m/s]
  double rate{0.0};                        ///< turn, arc [rad/s]
  std::array<double, 2> speed_range{0, 0};   ///< s_motion leg speeds [m/s]
  std::array<double, 2> rate_range{0, 0};    ///< s_motion leg turn-rate magnitudes [rad/s]
  std::array<double, 2> switch_range{0, 0};  ///< s_motion leg lengths [s]
  std::vector<Vec2> points;                ///< goto waypoints [m]
  SourceMark mark;
};

struct ObstacleSpec {
  std::string name;
  Shape shape;                    ///< default: the robot's shape
  Pose start;
  bool is_static{false};          ///< `static: true`
  Limits limits;                  ///< default: the robot's limits
  std::vector<ScriptStep> script;
  bool repeat{false};
  SourceMark mark;
};

struct WorldSpec {
  std::array<double, 2> size{0, 0};  ///< planning region [0,w]x[0,h] [m]
  bool walls{false};                 ///< solid walls along the region's border
  double margin{1.0};                ///< free space around the region [m]
};

struct SimParams {
  double physics_hz{100.0};      ///< fixed physics step rate [1/s]
  bool stop_on_collision{true};  ///< end the run as `collision` at the robot's first contact
};

/// Hostile conditions (`hostile:`), each off at its default. Every draw comes from the run's seed,
/// each condition on its own random stream, so turning one on changes no other draw.
struct ObstacleNoise {
  double position{0.0};   ///< std dev of each coordinate of a moving obstacle's broadcast position [m]
  double heading{0.0};    ///< std dev of its broadcast heading [rad]
  double speed{0.0};      ///< std dev of its broadcast forward speed [m/s]
  double turn_rate{0.0};  ///< std dev of its broadcast turn rate [rad/s]
};

/// Halts or reversals of the moving obstacles: each obstacle's own Poisson process.
struct ObstacleFault {
  double rate{0.0};  ///< expected starts per second of each moving obstacle [1/s]; 0: never
  double time{1.0};  ///< how long each lasts [s]
};

/// A kidnapped-robot step of the odometry the planner sees.
struct OdometryJump {
  double at{std::numeric_limits<double>::infinity()};  ///< when [s]; +inf: never
  double dx{0.0};                                      ///< world frame [m]
  double dy{0.0};                                      ///< world frame [m]
  double dtheta{0.0};                                  ///< heading [rad]
};

struct HostileSpec {
  double dropout{0.0};  ///< probability that a sensing cycle after t = 0 is lost
  double latency{0.0};  ///< age of the obstacles' states when the planner receives them [s]
  ObstacleNoise noise;
  ObstacleFault halts;      ///< the obstacle stands (commanded to zero)
  ObstacleFault reversals;  ///< the obstacle drives its script's command backwards (-v, -w)
  OdometryJump odometry_jump;
};

/// The hardware bridge (`ramp bridge`, `ramp sim-ros`): ROS topics and rates. Topic names are
/// ROS graph names, relative ones resolved in the node's namespace (ROS_NAMESPACE).
struct BridgeSpec {
  enum class OdomOrigin {
    start,  ///< each odometry frame's origin is that body's scenario start pose
    first,  ///< each body's first odometry message is taken as its scenario start pose
  };
  enum class CmdType {
    twist,          ///< geometry_msgs/Twist
    twist_stamped,  ///< geometry_msgs/TwistStamped (ROS 2 only)
  };
  enum class OdomQos {
    reliable,     ///< ROS 2's default profile: reliable, volatile, keep last 10
    sensor_data,  ///< ROS 2's sensor-data profile: best effort, volatile, keep last 5
  };
  std::string node{"ramp_bridge"};         ///< ROS node name of `ramp bridge`; `ramp sim-ros` adds "_sim"
  std::string cmd_vel{"cmd_vel"};          ///< robot velocity commands, geometry_msgs/Twist
  std::string odom{"odom"};                ///< robot odometry, nav_msgs/Odometry
  std::vector<std::string> obstacle_odom;  ///< per obstacle, in order ("" if static); default "<name>/odom"
  double command_hz{20.0};                 ///< velocity commands per second [1/s]
  double stale_timeout{0.2};               ///< robot odometry older than this stops the base [s]
  double startup_timeout{10.0};            ///< `bridge` waits this long for the robot's first odometry [s]
  OdomOrigin odom_origin{OdomOrigin::start};
  bool use_stamps{true};                   ///< age odometry by header.stamp (false: by arrival)
  double sim_odom_hz{50.0};                ///< `sim-ros`: odometry messages per second of each body [1/s]
  double sim_command_timeout{0.6};         ///< `sim-ros`: stop the robot when its last command is older [s]; 0: never
  CmdType cmd_type{CmdType::twist};        ///< the message type on cmd_vel
  OdomQos odom_qos{OdomQos::reliable};     ///< ROS 2: QoS of every odometry topic (ROS 1 has none)
};

struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed{1};
  double duration{60.0};  ///< sim time after which the run is a timeout [s]
  WorldSpec world;
  RobotSpec robot;
  std::vector<ObstacleSpec> obstacles;
  planner::PlannerParams planner;
  SimParams sim;
  HostileSpec hostile;    ///< every condition off by default
  BridgeSpec bridge;      ///< obstacle_odom has one entry per obstacle after loading
  std::string source;  ///< file it was loaded from
};

}  // namespace ramp::sim
