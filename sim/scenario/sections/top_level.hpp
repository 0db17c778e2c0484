#pragma once
// The top level's table: the scenario document's own keys, each section below it.

#include <optional>

#include "sim/scenario/field_reader.hpp"
#include "sim/scenario/key.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/sections/bridge.hpp"
#include "sim/scenario/sections/hostile.hpp"
#include "sim/scenario/sections/obstacles.hpp"
#include "sim/scenario/sections/planner.hpp"
#include "sim/scenario/sections/robot.hpp"
#include "sim/scenario/sections/sim.hpp"
#include "sim/scenario/sections/world.hpp"

namespace ramp::sim::format {

inline const TextRule kScenarioName{"[a-z0-9_-]+", 64,
                                    "must match [a-z0-9_-]+ (at most 64 characters): it names output folders",
                                    "`[a-z0-9_-]+`, 1 to 64 characters"};

constexpr std::size_t kMaxObstacles = 1000;  ///< obstacles in one scenario

template <>
struct Table<Scenario> {
  static constexpr const char* name = "scenario";
  static constexpr const char* what = "a map of scenario keys";
  template <class F>
  static void keys(Scenario& s, F&& f) {
    f(Key("name", "", "used in output folder names").required().must(kScenarioName), s.name);
    f(Key("description", "", "free text"), s.description);
    f(Key("seed", "",
          "seed of every random draw of the run (S-motion legs, motion error, planner); `--seed` overrides"),
      s.seed);
    f(Key("duration", "s", "sim time after which the run ends as `timeout`").positive(), s.duration);
    f(Key("world", "", "the planning region and its walls, see `world`").required(), s.world);
    f(Key("robot", "", "the robot that runs the planner, see `robot`").required(), s.robot);
    f(Key("obstacles", "", "bodies with scripted motion, see `obstacles[]`").at_most(kMaxObstacles), s.obstacles);
    f(Key("planner", "", "the planner's settings, see `planner`"), s.planner);
    f(Key("sim", "", "the simulator's settings, see `sim`"), s.sim);
    f(Key("hostile", "", "hostile conditions (sensing dropouts and latency, noise, obstacles that halt or reverse, "
                         "an odometry jump), each off by default, see `hostile`"),
      s.hostile);
    f(Key("bridge", "", "ROS topics and rates of `ramp bridge` and `ramp sim-ros`, see `bridge`"), s.bridge);
  }
};

/// The scenario of a parsed document; nullopt after errors in `c`.
std::optional<Scenario> read_scenario(Checker& c, const yaml::Node& root);

}  // namespace ramp::sim::format
