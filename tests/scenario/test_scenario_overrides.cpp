// `--set KEY=VALUE` overrides: applied to the document before it is checked, checked like the file.
// Errors of an override are reported as --set:K:COLUMN (K: its position among the overrides).

#include "test_scenario_helpers.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

namespace {

const std::string kBase = kMinimal +
    "obstacles:\n"
    "  - name: o\n"
    "    start: [3, 1, 0]\n"
    "    script:\n"
    "      - wait: 1\n";

}  // namespace

TEST_CASE("overrides change values by dotted path", "[scenario][set]") {
  const Scenario s = loads(kBase, {"planner.population=10", "robot.limits.v=0.5", "obstacles.0.start=[1,2,0]", "seed=3",
                                   "planner.mode=holonomic", "name=other", "obstacles.0.script.0.wait=2.5",
                                   "robot.start.2=0.25", "robot.shape={circle: 0.15}"});
  CHECK(s.planner.population == 10);
  CHECK(s.robot.limits.v == 0.5);
  CHECK(s.obstacles[0].start.x == 1.0);
  CHECK(s.obstacles[0].start.y == 2.0);
  CHECK(s.obstacles[0].start.theta == 0.0);
  CHECK(s.seed == 3);
  CHECK(s.planner.mode == "holonomic");
  CHECK(s.name == "other");
  CHECK(s.obstacles[0].script[0].time == 2.5);
  CHECK(s.robot.start.theta == 0.25);
  CHECK(s.robot.shape.kind == Shape::Kind::circle);
  CHECK(s.robot.shape.radius == 0.15);
  // The obstacle takes the robot's overridden shape and limits as its defaults.
  CHECK(s.obstacles[0].shape.kind == Shape::Kind::circle);
  CHECK(s.obstacles[0].limits.v == 0.5);
}

TEST_CASE("overrides create the absent maps the format allows", "[scenario][set]") {
  const Scenario s = loads(kBase, {"planner.population=7", "sim.physics_hz=200", "robot.motion_error.wheel_noise=0.1",
                                   "obstacles.0.limits.v=0.2", "world.walls=true", "duration=5"});
  CHECK(s.planner.population == 7);
  CHECK(s.sim.physics_hz == 200.0);
  CHECK(s.sim.stop_on_collision);  // the other keys of a created map keep their defaults
  CHECK(s.robot.motion_error.wheel_noise == 0.1);
  CHECK(s.robot.motion_error.period == 0.5);
  CHECK(s.obstacles[0].limits.v == 0.2);
  CHECK(s.obstacles[0].limits.w == 0.785398);
  CHECK(s.world.walls);
  CHECK(s.duration == 5.0);
  // A `planner:` that is present but empty takes keys too.
  CHECK(loads(kBase + "planner:\n", {"planner.population=9"}).planner.population == 9);
  // obstacles is created when a whole list is given.
  const Scenario t = loads("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n",
                           {"obstacles=[{name: x, start: [3, 3, 0]}]"});
  REQUIRE(t.obstacles.size() == 1);
  CHECK(t.obstacles[0].name == "x");
}

TEST_CASE("overrides: later overrides win", "[scenario][set]") {
  CHECK(loads(kBase, {"seed=3", "seed=4"}).seed == 4);
  CHECK(loads(kBase, {"robot.limits.v=-1", "robot.limits.v=0.4"}).robot.limits.v == 0.4);
}

TEST_CASE("overrides: a path outside the format is an error naming the override", "[scenario][set]") {
  // Columns point at the offending path segment.
  CHECK_ERROR(only_error(kBase, {"planner.populaton=10"}), "--set", 1, 9,
              "'planner.populaton=10': unknown key 'populaton' in planner (did you mean 'population'? allowed: mode, profile, population, sensing_hz");
  CHECK_ERROR(only_error(kBase, {"colour=red"}), "--set", 1, 1,
              "'colour=red': unknown key 'colour' in the top level (allowed: name, description");
  CHECK_ERROR(only_error(kBase, {"robot.limits.vmax=1"}), "--set", 1, 14,
              "unknown key 'vmax' in robot.limits (allowed: v, w, a, alpha, min_radius)");
  CHECK_ERROR(only_error(kBase, {"obstacles.0.script.0.jump=1"}), "--set", 1, 22,
              "unknown key 'jump' in obstacles.0.script.0 (allowed: wait, straight");
  // The second override is LINE 2.
  CHECK_ERROR(only_error(kBase, {"seed=2", "sim.hz=1"}), "--set", 2, 5, "'sim.hz=1': unknown key 'hz' in sim");
  // Nothing is created by an override that fails.
  const LoadResult r = load(kBase, {"robot.motion_error.bad=1"});
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].message.find("unknown key 'bad' in robot.motion_error") != std::string::npos);
}

TEST_CASE("overrides: bad indices and indexing a scalar", "[scenario][set]") {
  CHECK_ERROR(only_error(kBase, {"obstacles.1.start=[1,1,0]"}), "--set", 1, 11,
              "'obstacles.1.start=[1,1,0]': index 1 is out of range: obstacles has 1 entry");
  CHECK_ERROR(only_error(kBase, {"obstacles.x.name=a"}), "--set", 1, 11,
              "obstacles is a list: expected an index from 0, got 'x'");
  CHECK_ERROR(only_error(kBase, {"obstacles.-1.name=a"}), "--set", 1, 11, "expected an index from 0, got '-1'");
  CHECK_ERROR(only_error(kBase, {"robot.start.3=1"}), "--set", 1, 13, "index 3 is out of range: robot.start has 3 entries");
  CHECK_ERROR(only_error(kBase, {"obstacles.0.script.1.wait=1"}), "--set", 1, 20,
              "index 1 is out of range: obstacles.0.script has 1 entry");
  CHECK_ERROR(only_error(kBase, {"seed.x=1"}), "--set", 1, 6, "'seed.x=1': seed is a value: it has no part 'x'");
  CHECK_ERROR(only_error(kBase, {"robot.goal_tolerance.a.b=1"}), "--set", 1, 22, "robot.goal_tolerance is a value");
  CHECK_ERROR(only_error(kBase, {"robot.motion_error.wheel_bias.0=1"}), "--set", 1, 31,
              "robot.motion_error.wheel_bias is not in the file: index 0 is out of range");
  CHECK_ERROR(only_error(kBase, {"robot.start.x=1"}), "--set", 1, 13, "robot.start is a list: expected an index from 0, got 'x'");
  // A file whose `robot.limits` is a scalar: the override cannot go into it.
  CHECK_ERROR(load("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3], limits: 3}\n",
                   {"robot.limits.v=1"})
                  .errors.at(0),
              "--set", 1, 14, "robot.limits is a value: it has no part 'v'");
}

TEST_CASE("overrides: values are checked like the file", "[scenario][set]") {
  CHECK_ERROR(only_error(kBase, {"robot.limits.v=abc"}), "--set", 1, 16,
              "robot.limits.v: expected a number, got 'abc' (in --set 'robot.limits.v=abc')");
  CHECK_ERROR(only_error(kBase, {"robot.limits.v=-1"}), "--set", 1, 16, "robot.limits.v: must be > 0, got -1");
  CHECK_ERROR(only_error(kBase, {"planner.population=0"}), "--set", 1, 20,
              "planner.population: must be an integer between 1 and 1024, got '0'");
  CHECK_ERROR(only_error(kBase, {"planner.mode=fast"}), "--set", 1, 14, "planner.mode: unknown mode 'fast'");
  CHECK_ERROR(only_error(kBase, {"seed=\"3\""}), "--set", 1, 6, "seed: expected a non-negative integer, got the string '3'");
  CHECK_ERROR(only_error(kBase, {"seed="}), "--set", 1, 6, "seed: expected a non-negative integer, got an empty value");
  CHECK_ERROR(only_error(kBase, {"robot.start=[1,1]"}), "--set", 1, 13, "robot.start: expected a pose [x, y, theta], got 2 items");
  CHECK_ERROR(only_error(kBase, {"obstacles.0.start=[1,2,.nan]"}), "--set", 1, 24,
              "obstacles.0.start.2: must be a finite number, got '.nan'");
  CHECK_ERROR(only_error(kBase, {"robot.limits={v: 1, q: 2}"}), "--set", 1, 21, "unknown key 'q' in robot.limits");
  // The world's checks see overridden values: an overlap, a start outside the world.
  CHECK_ERROR(only_error(kBase, {"obstacles.0.start=[1.2,1,0]"}), "--set", 1, 19,
              "obstacles.0.start: obstacle 'o' overlaps the robot at the start");
  CHECK_ERROR(only_error(kBase, {"robot.start=[9,1,0]"}), "--set", 1, 13,
              "robot.start: (9, 1) is outside the world [0, 4] x [0, 4]");
  CHECK_ERROR(only_error(kBase, {"world.margin=-1"}), "--set", 1, 14, "world.margin: must be >= 0, got -1");
}

TEST_CASE("overrides: malformed overrides", "[scenario][set]") {
  CHECK_ERROR(only_error(kBase, {"planner.population"}), "--set", 1, 1,
              "'planner.population': expected KEY=VALUE, e.g. planner.population=10");
  CHECK_ERROR(only_error(kBase, {"=3"}), "--set", 1, 1, "'=3': empty key in the path");
  CHECK_ERROR(only_error(kBase, {"planner..population=3"}), "--set", 1, 9, "empty key in the path");
  CHECK_ERROR(only_error(kBase, {"planner.=3"}), "--set", 1, 9, "empty key in the path");
  CHECK_ERROR(only_error(kBase, {"obstacles.0.start=[1,2"}), "--set", 1, 19,
              "'obstacles.0.start=[1,2': VALUE: YAML syntax error");
  CHECK_ERROR(only_error(kBase, {"seed=" + std::string(100, '[')}), "--set", 1, 69, "VALUE: nesting deeper than 64 levels");
  CHECK_ERROR(only_error(kBase, {"seed=a\x01"}), "--set", 1, 7, "control character 0x01");
  // Whitespace around the path is ignored.
  CHECK(loads(kBase, {" planner.population =5"}).planner.population == 5);
}

TEST_CASE("overrides problems and file problems are reported together", "[scenario][set]") {
  const LoadResult r = load(kBase + "colour: red\n", {"seed=x", "nope"});
  INFO(all_errors(r));
  REQUIRE(r.errors.size() == 3);
  CHECK(r.errors[0].str() == "--set:2:1: 'nope': expected KEY=VALUE, e.g. planner.population=10");
  CHECK(r.errors[1].file == "t.yaml");
  CHECK(r.errors[2].str() == "--set:1:6: seed: expected a non-negative integer, got 'x' (in --set 'seed=x')");
}
