// Generated scenes: for every family and many seeds the scene loads without error, its start
// and goal are free and joined past the static geometry, its bodies apart, and the same seed
// and knobs give the same YAML; knobs are checked like scenario keys.

#include <cstdlib>
#include <set>

#include "sim/scenario/footprint_geometry.hpp"
#include "sim/scenario/generators/reachability.hpp"
#include "sim/scenario/generators/registry.hpp"
#include "sim/scenario/scenario_writer.hpp"
#include "test_scenario_helpers.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

namespace {

/// Seeds per family: RAMP_GEN_SEEDS, else 200.
std::uint64_t seeds() {
  const char* env = std::getenv("RAMP_GEN_SEEDS");
  return env && std::atoi(env) > 0 ? static_cast<std::uint64_t>(std::atoi(env)) : 200;
}

std::string yaml_of(const gen::Family& f, std::uint64_t seed, const std::vector<std::string>& sets = {}) {
  const gen::Generated g = f.generate(seed, sets, "--set");
  INFO(f.name << " seed " << seed << ": " << (g.errors.empty() ? "" : g.errors[0].str()));
  REQUIRE(g.scene.has_value());
  return scenario_yaml(*g.scene);
}

}  // namespace

TEST_CASE("every family: scenes that load, start and goal free and reachable, bodies apart, deterministic",
          "[generators]") {
  REQUIRE(gen::families().size() == 6);
  for (const gen::Family& f : gen::families()) {
    std::set<std::string> distinct;
    for (std::uint64_t seed = 1; seed <= seeds(); ++seed) {
      INFO(f.name << " seed " << seed);
      const std::string text = yaml_of(f, seed);
      const Scenario s = loads(text);  // the loader also refuses bodies that overlap at the start
      CHECK(s.seed == seed);
      CHECK(s.name.rfind(std::string("gen-") + f.name, 0) == 0);
      const gen::Reach r = gen::reach(s);
      CHECK(r.start_free);
      CHECK(r.goal_free);
      CHECK(r.reachable);
      // Apart by more than touching: every pair of bodies at the start.
      std::vector<PlacedFootprint> bodies{place(s.robot.shape, s.robot.start)};
      for (const auto& o : s.obstacles) bodies.push_back(place(o.shape, o.start));
      for (std::size_t i = 0; i < bodies.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) CHECK(separation(bodies[i], bodies[j]) > 0.0);
      CHECK(yaml_of(f, seed) == text);  // the same seed, the same scene
      distinct.insert(text);
    }
    CHECK(distinct.size() == seeds());  // every seed its own scene
  }
}

TEST_CASE("scenes with long static boxes have the planners check exact footprints", "[generators]") {
  // A rack or a wall as the circle of its circumradius closes the aisles and the door beside it.
  for (const gen::Family& f : gen::families()) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      INFO(f.name << " seed " << seed);
      const Scenario s = loads(yaml_of(f, seed));  // through the YAML: the file says so too
      bool long_box = false;
      for (const auto& o : s.obstacles)
        long_box |= o.is_static && o.shape.kind == Shape::Kind::box &&
                    std::max(o.shape.box[0], o.shape.box[1]) > 2.0 * std::min(o.shape.box[0], o.shape.box[1]);
      CHECK(s.planner.collision.exact_footprints == long_box);
    }
  }
  const gen::Family* w = gen::find_family("warehouse");
  REQUIRE(w != nullptr);
  CHECK(yaml_of(*w, 1).find("exact_footprints: true") != std::string::npos);
}

TEST_CASE("knobs change the scene and name it, the defaults name the family", "[generators]") {
  const gen::Family& crowd = *gen::find_family("crowd");
  const Scenario plain = loads(yaml_of(crowd, 5));
  CHECK(plain.name == "gen-crowd");
  CHECK(plain.obstacles.size() == 8);
  const Scenario twelve = loads(yaml_of(crowd, 5, {"obstacles=12", "speed=0.2"}));
  CHECK(twelve.obstacles.size() == 12);
  CHECK(twelve.name.rfind("gen-crowd-", 0) == 0);
  CHECK(twelve.name != plain.name);
  CHECK(twelve.obstacles[0].script.back().speed_range[1] == 0.2);
  CHECK(twelve.description == "generated: ramp generate crowd --seed 5 --set obstacles=12 --set speed=0.2");
  // Setting a knob to its default is no change.
  CHECK(loads(yaml_of(crowd, 5, {"obstacles=8"})).name == "gen-crowd");
  const gen::Family& warehouse = *gen::find_family("warehouse");
  const Scenario aisles = loads(yaml_of(warehouse, 3, {"aisles=5", "carts=0"}));
  std::size_t racks = 0;
  for (const auto& o : aisles.obstacles) racks += o.is_static;
  CHECK(racks >= 4);
  CHECK(aisles.obstacles.size() == racks);
}

TEST_CASE("knobs are checked like scenario keys: range, type, name", "[generators][errors]") {
  const gen::Family& crowd = *gen::find_family("crowd");
  const auto only = [&](const std::vector<std::string>& sets) {
    const gen::Generated g = crowd.generate(1, sets, "--set");
    CHECK_FALSE(g.scene.has_value());
    REQUIRE(g.errors.size() == 1);
    return g.errors[0];
  };
  CHECK_ERROR(only({"obstacles=100"}), "--set", 1, 11, "obstacles: must be an integer between 1 and 40, got '100'");
  CHECK_ERROR(only({"speed=fast"}), "--set", 1, 7, "speed: expected a number, got 'fast'");
  CHECK_ERROR(only({"speed=-1"}), "--set", 1, 7, "speed: must be between 0.05 and 1, got -1");
  CHECK_ERROR(only({"speeed=0.3"}), "--set", 1, 1,
              "unknown key 'speeed' in crowd's knobs (did you mean 'speed'? allowed: obstacles, speed, size, turn)");
  CHECK_ERROR(only({"obstacles"}), "--set", 1, 1, "expected KEY=VALUE");
  CHECK_ERROR(only({"size.x=3"}), "--set", 1, 6, "size is a value: it has no part 'x'");
  // Knobs that leave no room: a clear error, not a hang.
  const gen::Generated full = crowd.generate(1, {"obstacles=40", "size=3"}, "--set");
  CHECK_FALSE(full.scene.has_value());
  REQUIRE(full.errors.size() == 1);
  CHECK(full.errors[0].message.find("crowd: no scene for seed 1 (no room for obstacle") == 0);
  CHECK(full.errors[0].message.find("try other knobs") != std::string::npos);
  const gen::Generated door = gen::find_family("doorway")->generate(1, {"door=3", "width=3"}, "--set");
  REQUIRE(door.errors.size() == 1);
  CHECK(door.errors[0].message.find("a door of 3 m does not fit a wall of 3 m") != std::string::npos);
}

TEST_CASE("gen:FAMILY[:KNOB=VALUE,...] names a generated scene", "[generators]") {
  gen::GenSpec g;
  std::string why;
  REQUIRE(gen::parse_gen_spec("gen:crowd", g, why));
  CHECK(std::string(g.family->name) == "crowd");
  CHECK(g.sets.empty());
  REQUIRE(gen::parse_gen_spec("gen:crowd:obstacles=12,speed=0.3", g, why));
  CHECK(g.sets == std::vector<std::string>{"obstacles=12", "speed=0.3"});
  CHECK_FALSE(gen::parse_gen_spec("gen:mob", g, why));
  CHECK(why == "'gen:mob': unknown family 'mob' (one of crossing, head-on, crowd, clutter, warehouse, doorway)");
  CHECK_FALSE(gen::parse_gen_spec("gen:crowd:obstacles", g, why));
  CHECK(why.find("'obstacles' is not KNOB=VALUE") != std::string::npos);
  CHECK_FALSE(gen::parse_gen_spec("gen:crowd:", g, why));
  CHECK_FALSE(gen::is_gen_spec("scenarios/crowd.yaml"));
}

TEST_CASE("reachability: a wall across the world blocks, a gap in it lets through", "[generators]") {
  Scenario s = loads("name: t\nworld: {size: [6, 4], walls: true}\nrobot: {start: [0.5, 2, 0], goal: [5.5, 2]}\n"
                     "obstacles:\n  - {name: w, shape: {box: [0.2, 4]}, start: [3, 2, 0], static: true}\n");
  CHECK(gen::reach(s).start_free);
  CHECK_FALSE(gen::reach(s).reachable);
  CHECK(gen::reach(s).why() == "static obstacles and walls leave no way from the start to the goal");
  // A door of 0.5 m lets the robot (circumradius 0.2) through; one of 0.4 m does not.
  s.obstacles[0].shape.box = {0.2, 1.75};
  s.obstacles[0].start.y = 0.875;
  ObstacleSpec upper = s.obstacles[0];
  upper.start.y = 4.0 - 0.875;
  s.obstacles.push_back(upper);
  CHECK(gen::reach(s).reachable);
  s.obstacles[0].shape.box[1] = 1.8;
  s.obstacles[0].start.y = 0.9;
  s.obstacles[1].shape.box[1] = 1.8;
  s.obstacles[1].start.y = 3.1;
  CHECK_FALSE(gen::reach(s).reachable);
  // A moving obstacle across the way does not count; a static one on the goal does.
  s = loads(kMinimal + "obstacles:\n  - {name: o, shape: {box: [0.2, 4]}, start: [2, 2, 0]}\n");
  CHECK(gen::reach(s).reachable);
  s = loads(kMinimal + "obstacles:\n  - {name: o, start: [3.2, 3.2, 0], static: true}\n");
  CHECK_FALSE(gen::reach(s).goal_free);
}

TEST_CASE("the YAML writer gives back every bundled scenario", "[generators][writer]") {
  const std::string dir = std::string(RAMP_SOURCE_DIR) + "/scenarios/";
  for (const char* name : {"paper-three-dynamic", "paper-two-dynamic-one-static", "warehouse-aisle", "stop-on-path",
                           "bridge-lab", "corridor", "blocked"}) {
    INFO(name);
    const LoadResult r = load_scenario_file(dir + name + ".yaml");
    REQUIRE(r.scenario.has_value());
    const std::string text = scenario_yaml(*r.scenario);
    const Scenario back = loads(text);
    CHECK(scenario_yaml(back) == text);
    CHECK(back.obstacles.size() == r.scenario->obstacles.size());
    CHECK(back.robot.goal == r.scenario->robot.goal);
    CHECK(back.bridge.obstacle_odom == r.scenario->bridge.obstacle_odom);
    for (std::size_t i = 0; i < back.obstacles.size(); ++i) {
      CHECK(back.obstacles[i].script.size() == r.scenario->obstacles[i].script.size());
      CHECK(back.obstacles[i].limits.v == r.scenario->obstacles[i].limits.v);
      CHECK(back.obstacles[i].shape.footprint().radius == r.scenario->obstacles[i].shape.footprint().radius);
    }
  }
}
