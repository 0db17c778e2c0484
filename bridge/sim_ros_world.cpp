#include "bridge/sim_ros_world.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace ramp::bridge {

namespace {
constexpr double kLeaveS = 0.2;  ///< time for the last messages to leave before shutting down [s]
}  // namespace

SimRosWorld::SimRosWorld(const sim::Scenario& sc, const Say& say)
    : sc_(sc), say_(say), sim_(sc, SimBaseParams::from(sc)), robot_frame_(sc.robot.start, OdomFrame::Origin::start) {
  frames_.reserve(sc.obstacles.size());
  for (const auto& o : sc.obstacles) frames_.emplace_back(o.start, OdomFrame::Origin::start);
}

void SimRosWorld::command(double v, double w) {
  if (!std::isfinite(v) || !std::isfinite(w)) {
    {
      std::lock_guard<std::mutex> l(m_);
      if (!warned_) say_("sim-ros: non-finite command on " + sc_.bridge.cmd_vel + ": the robot stops");
      warned_ = true;
    }
    sim_.send(Twist{});
    return;
  }
  sim_.send(Twist{v, w});
}

sim::RunSummary SimRosWorld::run(StopFlag& stop, const RosClock& clock, const Publish& publish) {
  say_("sim-ros: publishing " + sc_.bridge.odom + "; the clock starts with the first command on " + sc_.bridge.cmd_vel);
  const sim::RunSummary sum = sim_.run(stop, [&](const OdometrySample& r, const std::vector<ObstacleSample>& obs) {
    const double stamp = clock();
    publish(Body{true, 0}, odometry_of(robot_frame_, r.state, stamp));
    for (const ObstacleSample& o : obs) {
      const auto k = static_cast<std::size_t>(o.index);
      publish(Body{false, k}, odometry_of(frames_[k], o.state, stamp - (o.received - o.state.t)));  // hostile.latency
    }
  });
  std::this_thread::sleep_for(std::chrono::duration<double>(kLeaveS));
  return sum;
}

}  // namespace ramp::bridge
