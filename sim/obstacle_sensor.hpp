#pragma once
// What the planner receives of the obstacles' broadcasts under the hostile conditions: a
// sensing cycle after t = 0 lost with probability hostile.dropout, states hostile.latency old
// (stamped with the time they were measured), Gaussian noise on each moving obstacle's state
// (hostile.noise). Each draws from a stream of its own of the run's seed, and the noise is drawn
// for lost cycles too, so turning one condition on changes no other draw. With every condition
// off it passes the broadcast states through unchanged.

#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "planner/planner.hpp"
#include "planner/rng.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

class ObstacleSensor {
 public:
  /// `is_static[i]`: obstacle i is static (known from the map: no noise).
  ObstacleSensor(const HostileSpec& hostile, std::uint64_t seed, std::vector<bool> is_static);

  /// Whether states must be recorded every physics step (hostile.latency > 0).
  bool records() const { return latency_ > 0.0; }
  /// Keep every obstacle's broadcast state of time t, in the obstacles' order (every physics
  /// step, when records()).
  void record(double t, std::vector<BodyState> states);

  /// A sensing cycle at time t from the broadcast states `now`: false if it is lost (`out` is
  /// then left as it was); otherwise `out` is what the planner receives.
  bool sense(double t, const std::vector<planner::ObstacleObservation>& now,
             std::vector<planner::ObstacleObservation>& out);

 private:
  void add_noise(std::vector<planner::ObstacleObservation>& obs);

  HostileSpec h_;
  std::vector<bool> is_static_;
  double latency_{0.0};
  bool noisy_{false};
  Rng dropout_rng_, noise_rng_;
  /// The recorded states, oldest first: (time [s], every obstacle's state).
  std::deque<std::pair<double, std::vector<BodyState>>> history_;
};

}  // namespace ramp::sim
