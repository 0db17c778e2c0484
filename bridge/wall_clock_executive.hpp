#pragma once
// The wall-clock executive: the planner the simulator runs, through the same API, driving a
// Base in real time. Planning cycles run back to back in their own thread (sim::PlanningLoop,
// shared with `ramp run --realtime`); this thread runs sensing cycles at planner.sensing_hz,
// control cycles when the planner sets them, and sends velocity commands from the planner's
// command() at a fixed rate.
//
// Safety: robot odometry older than stale_timeout, or a planner fault (a cycle returning
// invalid_input, or throwing), sends zero velocity at once, without waiting for the planner,
// and says so; zero is sent every command period while the odometry stays stale, and the
// commands resume when it is fresh again. A stop request (SIGINT, SIGTERM, SIGHUP) and the goal send
// zero velocity before returning.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "bridge/base.hpp"
#include "bridge/stop_flag.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/statistics.hpp"

namespace ramp::bridge {

struct WallClockParams {
  double command_hz{20.0};       ///< velocity commands per second [1/s]
  double stale_timeout{0.2};     ///< robot odometry older than this stops the base [s]
  double startup_timeout{10.0};  ///< wait this long for the first robot odometry (and the obstacles') [s]
  double duration{60.0};         ///< give up after this long without the goal [s]

  /// bridge.command_hz, bridge.stale_timeout, bridge.startup_timeout and duration of a scenario.
  static WallClockParams from(const sim::Scenario& sc);
};

enum class BridgeOutcome {
  goal,         ///< reached: the planner's goal check on the robot's odometry
  timeout,      ///< `duration` passed
  interrupted,  ///< a stop request
  fault,        ///< a planner fault or an exception
  no_odometry,  ///< no robot odometry within startup_timeout
};
const char* to_string(BridgeOutcome o);

struct BridgeReport {
  BridgeOutcome outcome{BridgeOutcome::timeout};
  std::string reason;                  ///< what ended it, in words
  std::optional<double> time_to_goal;  ///< from the planner's start [s]
  double run_time{0.0};                ///< from the planner's start to the end [s]
  std::int64_t planning_cycles{0}, control_cycles{0}, sensing_cycles{0}, trajectory_switches{0};
  double planning_hz{0.0};             ///< planning cycles per wall second, back to back [1/s]
  sim::Moments planning_cycle_ms;      ///< compute time of a planning cycle [ms]
  sim::Moments command_latency_ms;     ///< from the arrival of robot odometry to the command sent from it [ms]
  sim::Moments odometry_age_ms;        ///< from the odometry's measurement (stamp) to the command sent from it [ms]
  std::int64_t commands{0};            ///< velocity commands sent (zero ones included)
  int stale_stops{0};                  ///< times the base was stopped for stale odometry
  double stale_time{0.0};              ///< time spent stopped for stale odometry [s]
  std::vector<std::string> missing;    ///< moving obstacles never heard from at the start
};

/// Messages for the user (stderr by default), one line each, without the newline.
using Say = std::function<void(const std::string&)>;

/// Drive `base` with the scenario's planner until the goal, `duration`, a fault or `stop`.
BridgeReport run_wall_clock(Base& base, const sim::Scenario& sc, const WallClockParams& params, StopFlag& stop,
                            const Say& say = {});

}  // namespace ramp::bridge
