#pragma once
// The odometry a transport of the bridge receives, as the executive reads it (Base::robot(),
// Base::obstacles()): each message placed in the world by its body's odometry frame (the
// body's scenario start pose, bridge.odom_origin), its time taken from its stamp
// (bridge.use_stamps) or its arrival, and kept as the latest sample of the robot and of each
// moving obstacle. A message with a NaN or infinite value is dropped, with a warning (once).
// Every ROS transport uses it; messages may arrive on any thread.

#include <cstddef>
#include <mutex>
#include <vector>

#include "bridge/base.hpp"
#include "bridge/frames.hpp"
#include "bridge/planar_odometry.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::bridge {

class OdometryInbox {
 public:
  /// `clock` ages the stamps (the transport's ROS clock).
  OdometryInbox(const sim::Scenario& sc, RosClock clock);

  /// A message on bridge.odom.
  void robot_message(const PlanarOdometry& m);
  /// A message on bridge.obstacle_odom[index] (index: the obstacle's in the scenario).
  void obstacle_message(std::size_t index, const PlanarOdometry& m);

  OdometrySample robot() const;
  void obstacles(std::vector<ObstacleSample>& out) const;

 private:
  /// The message as a world-frame state; false (with a warning, once) if it is not finite.
  bool convert(const PlanarOdometry& m, OdomFrame& frame, const std::string& topic, BodyState& out, double& received);

  const sim::Scenario& sc_;
  RosClock clock_;
  mutable std::mutex m_;  // guards everything below (frames fix themselves on their first message)
  OdomFrame robot_frame_;
  std::vector<OdomFrame> frames_;  ///< one per scenario obstacle
  bool warned_nonfinite_{false};
  OdometrySample robot_;
  std::vector<ObstacleSample> obstacles_;
};

}  // namespace ramp::bridge
