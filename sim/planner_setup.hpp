#pragma once
// A scenario's planner, by its planner.mode, through the registry (planner/registry.hpp): its
// robot, goal, region (with the world's free margin, none inside walls), parameters and seed;
// for a clairvoyant planner also the obstacles' future (sim/obstacle_future_recorder.hpp).
// The simulator and the bridge both plan with it.

#include <functional>
#include <memory>

#include "planner/registry.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

/// The scenario's task: its region, the world's free margin (none inside walls) and the goal.
planner::Task task_of(const Scenario& scenario);

planner::PlannerSetup planner_setup(const Scenario& scenario);

/// `clock`: seconds of a steady clock in real-time runs, empty in lockstep ones.
std::unique_ptr<planner::Planner> make_planner(const Scenario& scenario, std::function<double()> clock = {});

}  // namespace ramp::sim
