#pragma once
// `ramp sim-ros` whatever ROS carries it: the scenario's Box2D world (SimBase) taking the
// robot's commands and publishing each body's odometry in its own odometry frame (origin at
// the body's start pose), at bridge.sim_odom_hz. Its clock starts with the first command. The
// transports (bridge/ros_sim.cpp, bridge/ros2/ros2_sim.cpp) only carry the messages.

#include <cstddef>
#include <functional>
#include <mutex>
#include <vector>

#include "bridge/frames.hpp"
#include "bridge/planar_odometry.hpp"
#include "bridge/sim_base.hpp"
#include "bridge/stop_flag.hpp"
#include "bridge/wall_clock_executive.hpp"
#include "sim/run_summary.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::bridge {

class SimRosWorld {
 public:
  /// Which body a message is of: the robot, or obstacle `index` of the scenario.
  struct Body {
    bool robot{true};
    std::size_t index{0};
  };
  /// Publishes one body's odometry; called from run()'s thread.
  using Publish = std::function<void(const Body& body, const PlanarOdometry& m)>;

  SimRosWorld(const sim::Scenario& sc, const Say& say);

  /// A message on bridge.cmd_vel (any thread): v [m/s], w [rad/s]; a non-finite one stops the
  /// robot, with a warning (once).
  void command(double v, double w);

  /// Run until the goal, a collision, the scenario's duration or `stop` (a timeout), publishing
  /// the robot and every moving obstacle at each of the world's publications, stamped by `clock`;
  /// then wait a moment for the last messages to leave.
  sim::RunSummary run(StopFlag& stop, const RosClock& clock, const Publish& publish);

 private:
  const sim::Scenario& sc_;
  Say say_;
  SimBase sim_;
  OdomFrame robot_frame_;
  std::vector<OdomFrame> frames_;  ///< one per scenario obstacle
  std::mutex m_;
  bool warned_{false};
};

}  // namespace ramp::bridge
