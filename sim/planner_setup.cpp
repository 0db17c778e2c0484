#include "sim/planner_setup.hpp"

#include <utility>

#include "sim/obstacle_future_recorder.hpp"

namespace ramp::sim {

planner::Task task_of(const Scenario& sc) {
  planner::Task t;
  t.region = Vec2(sc.world.size[0], sc.world.size[1]);
  t.region_margin = sc.world.walls ? 0.0 : sc.world.margin;
  t.goal = sc.robot.goal;
  t.has_goal_theta = sc.robot.has_goal_theta;
  t.goal_theta = sc.robot.goal_theta;
  t.goal_tolerance = sc.robot.goal_tolerance;
  return t;
}

planner::PlannerSetup planner_setup(const Scenario& sc) {
  planner::PlannerSetup s;
  s.params = sc.planner;
  s.robot = planner::RobotModel{sc.robot.shape.footprint(), sc.robot.limits, sc.robot.wheel_base};
  s.task = task_of(sc);
  s.seed = sc.seed;
  const planner::PlannerEntry* entry = planner::find_planner(sc.planner.mode);
  if (entry && entry->clairvoyant) s.future = record_obstacle_future(sc);
  return s;
}

std::unique_ptr<planner::Planner> make_planner(const Scenario& sc, std::function<double()> clock) {
  planner::PlannerSetup s = planner_setup(sc);
  s.clock = std::move(clock);
  return planner::make_planner(s);
}

}  // namespace ramp::sim
