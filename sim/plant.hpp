#pragma once
// The plant: the one place that steps a scenario's world. The Box2D world of the robot and the
// obstacles, the obstacles' scripts, the robot's motion error and odometry, the ground-truth
// metrics, the trace hash and the end of the run. The lockstep executive (sim/executive.hpp)
// and the bridge's simulated base (bridge/sim_base.hpp) both drive it, one step at a time.

#include <optional>
#include <string>
#include <vector>

#include "planner/planner.hpp"
#include "sim/obstacle_disruption.hpp"
#include "sim/obstacle_script.hpp"
#include "sim/obstacle_sensor.hpp"
#include "sim/odometry.hpp"
#include "sim/outcome.hpp"
#include "sim/plant_options.hpp"
#include "sim/run_metrics.hpp"
#include "sim/run_summary.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/trace_hash.hpp"
#include "sim/world.hpp"

namespace ramp::sim {

class Plant {
 public:
  /// The world at t = 0. The plant keeps a reference to `scenario`: it must outlive the plant.
  explicit Plant(const Scenario& scenario, const PlantOptions& options = {});

  const Scenario& scenario() const { return sc_; }
  const World& world() const { return world_; }
  double time() const { return world_.time(); }
  double dt() const { return world_.dt(); }
  int body_count() const { return world_.body_count(); }
  /// Ground truth of body i (0 the robot, 1.. the obstacles).
  BodyKinematics kinematics(int i) const { return world_.kinematics(i); }

  /// The robot's odometry now: what a planner sees of the robot.
  const BodyState& odometry() const { return odometry_.state(); }
  /// Every obstacle's state now as it would broadcast it (id: its index in the scenario), static
  /// ones included, stamped with the sim time: ground truth.
  void observe(std::vector<planner::ObstacleObservation>& out) const;
  /// A sensing cycle now: what the planner receives of observe() under the scenario's hostile
  /// conditions (sim/obstacle_sensor.hpp). False: the cycle is lost and `out` is left as it was.
  bool sense(std::vector<planner::ObstacleObservation>& out);

  /// One physics step: the robot driven by `robot_command`, the obstacles by their scripts;
  /// then odometry, metrics (`paused`: the planner paused for imminent collision), contacts,
  /// trace hash.
  void step(const Twist& robot_command, bool paused = false);
  /// What disrupts obstacle i (0-based, the scenario's order) at the last step.
  ObstacleDisruption::State disruption(std::size_t i) const { return disruption_states_[i]; }
  /// Contacts of the robot that began in the last step.
  const std::vector<Contact>& new_contacts() const { return world_.robot_contacts(); }
  int collisions() const { return collisions_; }

  /// The end the last step brought, if any: the goal, a collision (sim.stop_on_collision), or the
  /// scenario's duration (timeout).
  std::optional<Outcome> ended() const;
  /// The outcome of a run that ends now for `reason` (a timeout after a contact is a collision).
  Outcome final_outcome(Outcome reason) const;

  /// The ground-truth fields of a summary: scenario, seed, outcome, time to goal, sim time,
  /// steps, collisions, metrics, trace hash.
  void summarize(Outcome outcome, RunSummary& s) const;

 private:
  void hash_poses();
  void record_for_sensor();

  const Scenario& sc_;
  World world_;
  std::vector<ObstacleScript> scripts_;
  std::vector<ObstacleDisruption> disruptions_;
  std::vector<ObstacleDisruption::State> disruption_states_;
  ObstacleSensor sensor_;
  std::vector<planner::ObstacleObservation> broadcast_;  ///< scratch of sense()
  Odometry odometry_;
  bool odometry_jumped_{false};
  RunMetrics metrics_;
  TraceHash hash_;
  std::vector<Twist> commands_;
  int collisions_{0};
  std::string first_collision_with_;
  std::optional<double> goal_at_;  ///< when the robot reached the goal [s]
};

}  // namespace ramp::sim
