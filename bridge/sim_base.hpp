#pragma once
// The Box2D world of a scenario as a base, paced by the wall clock: it takes the robot's
// velocity commands, moves the robot (with the scenario's motion error) and the scripted
// obstacles, and publishes the robot's odometry and each moving obstacle's state. `ramp
// sim-ros` puts it on ROS topics; the bridge's tests drive it in-process. It ends, as `ramp
// run` does, at the goal, a collision or the scenario's duration, with the same summary.

#include <functional>
#include <mutex>
#include <utility>
#include <vector>

#include "bridge/base.hpp"
#include "bridge/stop_flag.hpp"
#include "sim/run_summary.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::bridge {

struct SimBaseParams {
  double odom_hz{50.0};         ///< states published per second [1/s] (at most the physics rate)
  double command_timeout{0.6};  ///< a command older than this stops the robot, as a base's watchdog [s]; 0: never
  bool wait_for_command{true};  ///< hold the world at t = 0, publishing, until the first command arrives

  /// bridge.sim_odom_hz and bridge.sim_command_timeout of the scenario.
  static SimBaseParams from(const sim::Scenario& sc);
};

class SimBase : public Base {
 public:
  SimBase(const sim::Scenario& scenario, const SimBaseParams& params);

  void send(const Twist& cmd) override;
  OdometrySample robot() const override;
  void obstacles(std::vector<ObstacleSample>& out) const override;

  /// Called from run()'s thread after each publication, outside the base's lock.
  using OnPublish = std::function<void(const OdometrySample& robot, const std::vector<ObstacleSample>& obstacles)>;

  /// Run until the goal, a collision (sim.stop_on_collision), the scenario's duration or `stop`
  /// (which ends the run as a timeout). Summary fields of the planner stay zero: it runs elsewhere.
  sim::RunSummary run(StopFlag& stop, const OnPublish& on_publish = {});

  /// Commands as they arrived: (time [s, steady], command); at most the last 100000.
  std::vector<std::pair<double, Twist>> commands() const;
  /// True once the first command arrived (the world's clock then runs).
  bool started() const;

 private:
  const sim::Scenario& sc_;
  SimBaseParams params_;
  mutable std::mutex m_;
  Twist command_;
  double command_at_{-1.0};  ///< [s, steady]; < 0: none yet
  std::vector<std::pair<double, Twist>> log_;
  OdometrySample robot_;
  std::vector<ObstacleSample> obstacles_;
};

}  // namespace ramp::bridge
