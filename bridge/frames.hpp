#pragma once
// Frames of the bridge (REP-103: x forward, y left, theta counter-clockwise; REP-105: each
// base's odometry frame is fixed in the world). Odometry arrives in each body's own odometry
// frame; the scenario's start pose of that body places the frame in the world.

#include "planner/types.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::bridge {

/// a then b: the pose b, given in the frame a, in a's parent frame.
Pose compose(const Pose& a, const Pose& b);
/// The pose that undoes a: compose(a, inverse(a)) is the identity.
Pose inverse(const Pose& a);

struct Quaternion {
  double x{0.0}, y{0.0}, z{0.0}, w{1.0};
};
/// Heading about +z of a rotation [rad], (-pi, pi]; other rotations are ignored (a planar base).
double yaw_of(const Quaternion& q);
Quaternion quaternion_of_yaw(double yaw);

/// One body's odometry frame in the world.
class OdomFrame {
 public:
  using Origin = sim::BridgeSpec::OdomOrigin;
  /// origin start: the frame's origin is `start`; first: the first pose received is `start`.
  OdomFrame(const Pose& start, Origin origin);

  /// World pose of a pose in the odometry frame; with origin first, the first call fixes the frame.
  Pose to_world(const Pose& odom);
  /// Pose in the odometry frame of a world pose (origin start; `ramp sim-ros` publishes these).
  Pose to_odom(const Pose& world) const;

 private:
  Pose start_;
  Pose world_from_odom_;
  bool fixed_{false};
};

}  // namespace ramp::bridge
