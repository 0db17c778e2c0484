#include "planner/registry.hpp"

#include <stdexcept>

#include "planner/direct/direct_planner.hpp"
#include "planner/dwa/dwa_planner.hpp"
#include "planner/oracle/oracle_planner.hpp"
#include "planner/ramp/ramp_planner.hpp"
#ifdef RAMP_HAVE_OMPL  // the build has OMPL and the target ramp_planner_ompl (CMakeLists.txt)
#include "planner/ompl/ompl_planner.hpp"
#endif

namespace ramp::planner {

const char* to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::paused: return "paused";
    case Status::goal_reached: return "goal_reached";
    case Status::no_trajectory: return "no_trajectory";
    case Status::invalid_input: return "invalid_input";
  }
  return "?";
}

const char* to_string(Activity a) {
  switch (a) {
    case Activity::none: return "none";
    case Activity::following: return "following";
    case Activity::turning: return "turning_in_place";
    case Activity::paused: return "paused";
    case Activity::backing_off: return "backing_off";
    case Activity::at_goal: return "at_goal";
  }
  return "?";
}

const std::vector<PlannerEntry>& planner_registry() {
  static const std::vector<PlannerEntry> entries = [] {
    std::vector<PlannerEntry> e;
    e.push_back({"hybrid", "RAMP-H: hybrid trajectories (a Bezier curve, then straight segments) evolved by genetic operators",
                 [](const PlannerSetup& s) -> std::unique_ptr<Planner> {
                   return std::make_unique<RampPlanner>(s.params, s.robot, s.task, s.seed, true, s.clock);
                 },
                 "", false});
    e.push_back({"holonomic", "RAMP with straight segments and stop-and-rotate at knots (the paper's Table I baseline)",
                 [](const PlannerSetup& s) -> std::unique_ptr<Planner> {
                   return std::make_unique<RampPlanner>(s.params, s.robot, s.task, s.seed, false, s.clock);
                 },
                 "", false});
    e.push_back({"direct", "drive straight at the goal with no avoidance: a reference, not a planner",
                 [](const PlannerSetup& s) -> std::unique_ptr<Planner> {
                   return std::make_unique<DirectPlanner>(s.params.direct, s.robot, s.task);
                 },
                 "", false});
    e.push_back({"ompl",
                 "OMPL baseline: RRTConnect on a Dubins space from the robot's state against the obstacles' "
                 "predictions, simplified, replanned when the path is predicted to collide and at a fixed rate",
#ifdef RAMP_HAVE_OMPL
                 [](const PlannerSetup& s) -> std::unique_ptr<Planner> {
                   return std::make_unique<OmplPlanner>(s.params, s.robot, s.task, s.seed, s.clock);
                 },
                 "",
#else
                 nullptr,
                 "ramp was built without OMPL; install libompl-dev (e.g. with scripts/setup.sh) and configure the "
                 "build again (cmake -S . -B build, with RAMP_WITH_OMPL on, its default)",
#endif
                 false});
    e.push_back({"oracle",
                 "the clairvoyant bound: the minimum-time collision-free motion against the obstacles' exact future "
                 "(simulator only)",
                 [](const PlannerSetup& s) -> std::unique_ptr<Planner> {
                   if (!s.future) throw std::invalid_argument("planner 'oracle' needs the obstacles' future");
                   return std::make_unique<OraclePlanner>(s.params, s.robot, s.task, s.future);
                 },
                 "", true});
    e.push_back({"dwa", "the dynamic window approach (Fox, Burgard and Thrun 1997) with an NF1 path around standing obstacles",
                 [](const PlannerSetup& s) -> std::unique_ptr<Planner> {
                   return std::make_unique<DwaPlanner>(s.params, s.robot, s.task);
                 },
                 "", false});
    return e;
  }();
  return entries;
}

const PlannerEntry* find_planner(const std::string& name) {
  for (const PlannerEntry& e : planner_registry())
    if (e.name == name) return &e;
  return nullptr;
}

std::string planner_names() {
  std::string out;
  for (const PlannerEntry& e : planner_registry()) out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

std::unique_ptr<Planner> make_planner(const PlannerSetup& setup) {
  const PlannerEntry* e = find_planner(setup.params.mode);
  if (!e) throw std::invalid_argument("unknown planner '" + setup.params.mode + "' (one of " + planner_names() + ")");
  if (!e->make) throw std::invalid_argument("planner '" + e->name + "' is not available: " + e->unavailable);
  return e->make(setup);
}

}  // namespace ramp::planner
