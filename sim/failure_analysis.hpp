#pragma once
// Why a run failed: what happened at the robot's first contact (which body, both bodies' speeds
// just before it, what the planner was doing and whether it judged its trajectory clear, how far
// the obstacle was from where its last sensing predicted it), and one cause per failed run, which
// the batch tables count.

#include <limits>
#include <string>
#include <vector>

#include "planner/planner.hpp"
#include "planner/prediction.hpp"
#include "sim/world.hpp"

namespace ramp::sim {

struct FirstContact {
  bool happened{false};
  double t{0.0};                 ///< [s]
  std::string with;              ///< the other body's name ("wall", "edge" for boundaries)
  double robot_v{0.0};           ///< forward speed just before the contact [m/s] (ground truth)
  double robot_w{0.0};           ///< turn rate just before [rad/s]
  double obstacle_v{0.0};        ///< the obstacle's forward speed just before [m/s]; 0 for boundaries
  double obstacle_w{0.0};        ///< [rad/s]
  std::string activity;          ///< planner::to_string(planner::Activity)
  bool judged_clear{false};      ///< the planner judged what it followed collision-free at its last check
  /// Distance between where the obstacle's last sensing predicted it at t and where it was [m];
  /// NaN for boundaries and obstacles never sensed.
  double prediction_error{std::numeric_limits<double>::quiet_NaN()};
  double prediction_age{std::numeric_limits<double>::quiet_NaN()};  ///< t minus that sensing's time [s]
};

/// A prediction this far off [m] counts as the obstacle having changed course (`mispredicted`).
inline constexpr double kMispredicted = 0.1;

/// The first contact from the bodies before and after the step in which it began, the planner's
/// activity then, and the obstacles as last sensed (prediction model, parameters and the world's
/// edges of `task` as the planners use them).
FirstContact analyse_contact(const Contact& contact, const std::vector<BodyKinematics>& before,
                             const std::vector<BodyKinematics>& after, const planner::ActivityReport& activity,
                             const std::vector<planner::ObstacleObservation>& last_sensed,
                             const planner::PredictionParams& prediction, const planner::Task& task);

/// One cause of a run that did not reach the goal, "" for a goal:
///   wall               touched a wall or the world's edge
///   hit_at_rest        the robot stood (|v| < 0.02 m/s, |w| < 0.1 rad/s): paused, at its goal, waiting
///   hit_backing_off    backing away while paused
///   hit_turning        turning in place
///   mispredicted       following a trajectory judged clear; the obstacle was more than kMispredicted
///                      from its prediction
///   judged_clear       following a trajectory judged clear, the prediction close: margins too small
///   known_danger       following a trajectory it knew to collide (nothing better, or too late)
///   stopped_short, timeout, fault, ...   the outcome itself, when there was no contact
std::string failure_cause(const std::string& outcome, const FirstContact& contact);

/// Every cause failure_cause() may give, in table order.
const std::vector<std::string>& failure_causes();

}  // namespace ramp::sim
