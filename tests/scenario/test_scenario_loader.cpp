// The scenario loader: defaults, every script step, and each class of error with its position.
// Columns are counted by hand from the texts below (1-based).

#include <cmath>
#include <limits>

#include "planner/planner_params.hpp"
#include "test_scenario_helpers.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

namespace {

// Lines 1-3 of most texts below: the minimal valid scenario.
const std::string kBase = kMinimal;

}  // namespace

TEST_CASE("a minimal scenario takes every default of SCENARIO_FORMAT.md", "[scenario]") {
  const Scenario s = loads(kBase);
  CHECK(s.name == "t");
  CHECK(s.description.empty());
  CHECK(s.seed == 1);
  CHECK(s.duration == 60.0);
  CHECK(s.source == "t.yaml");

  CHECK(s.world.size == std::array<double, 2>{4.0, 4.0});
  CHECK_FALSE(s.world.walls);
  CHECK(s.world.margin == 1.0);

  const RobotSpec& r = s.robot;
  CHECK(r.shape.kind == Shape::Kind::octagon);
  CHECK(r.shape.radius == 0.2);
  CHECK(r.start.x == 1.0);
  CHECK(r.start.y == 1.0);
  CHECK(r.start.theta == 0.0);
  CHECK(r.goal == Vec2(3.0, 3.0));
  CHECK_FALSE(r.has_goal_theta);
  CHECK(r.goal_tolerance == 0.2);
  CHECK(r.limits.v == 0.33);
  CHECK(r.limits.w == 0.785398);
  CHECK(r.limits.a == 1.0);
  CHECK(r.limits.alpha == 1.570796);
  CHECK(r.limits.min_radius == 0.21);
  CHECK(r.wheel_base == 0.23);
  CHECK(r.motion_error.wheel_bias == std::array<double, 2>{1.0, 1.0});
  CHECK(r.motion_error.wheel_noise == 0.0);
  CHECK(r.motion_error.period == 0.5);
  CHECK(r.motion_error.odometry == std::array<double, 2>{0.0, 0.0});

  CHECK(s.obstacles.empty());

  CHECK(s.planner.mode == "hybrid");
  CHECK(s.planner.population == 3);
  CHECK(s.planner.cycles.sensing_hz == 15.0);
  CHECK(s.planner.cycles.planning_hz == 20.0);
  // Every other planner key keeps the default of its struct.
  planner::PlannerParams defaults;
  std::vector<double> loaded, expected;
  auto collect = [](std::vector<double>& out) {
    return [&out](const planner::ParamInfo&, auto& field) { out.push_back(static_cast<double>(field)); };
  };
  planner::PlannerParams copy = s.planner;
  planner::for_each_param(copy, collect(loaded));
  planner::for_each_param(defaults, collect(expected));
  CHECK(loaded == expected);

  CHECK(s.sim.physics_hz == 100.0);
  CHECK(s.sim.stop_on_collision);
}

TEST_CASE("every key of the format is read", "[scenario]") {
  const Scenario s = loads(
      "name: full_1-x\n"
      "description: all keys\n"
      "seed: 18446744073709551615\n"
      "duration: 12.5\n"
      "world: {size: [5, 3], walls: true, margin: 0.5}\n"
      "robot:\n"
      "  shape: {polygon: [[-0.1, -0.1], [0.2, 0], [-0.1, 0.1]]}\n"
      "  start: [1, 1, 0.5]\n"
      "  goal: [4, 2, -1.5]\n"
      "  goal_tolerance: 0.4\n"
      "  limits: {v: 0.5, w: 1, a: 2, alpha: 3, min_radius: 0.3}\n"
      "  wheel_base: 0.3\n"
      "  motion_error: {wheel_bias: [0.98, 1.02], wheel_noise: 0.05, period: 1.5, odometry: [0.01, 0.02]}\n"
      "planner: {mode: holonomic, population: 7, sensing_hz: 10, planning_hz: 30}\n"
      "sim: {physics_hz: 200, stop_on_collision: false}\n");
  CHECK(s.name == "full_1-x");
  CHECK(s.description == "all keys");
  CHECK(s.seed == std::numeric_limits<std::uint64_t>::max());
  CHECK(s.duration == 12.5);
  CHECK(s.world.size == std::array<double, 2>{5.0, 3.0});
  CHECK(s.world.walls);
  CHECK(s.world.margin == 0.5);
  REQUIRE(s.robot.shape.kind == Shape::Kind::polygon);
  REQUIRE(s.robot.shape.polygon.size() == 3);
  CHECK(s.robot.shape.polygon[1] == Vec2(0.2, 0.0));
  CHECK(s.robot.start.theta == 0.5);
  CHECK(s.robot.has_goal_theta);
  CHECK(s.robot.goal_theta == -1.5);
  CHECK(s.robot.goal == Vec2(4.0, 2.0));
  CHECK(s.robot.goal_tolerance == 0.4);
  CHECK(s.robot.limits.v == 0.5);
  CHECK(s.robot.limits.w == 1.0);
  CHECK(s.robot.limits.a == 2.0);
  CHECK(s.robot.limits.alpha == 3.0);
  CHECK(s.robot.limits.min_radius == 0.3);
  CHECK(s.robot.wheel_base == 0.3);
  CHECK(s.robot.motion_error.wheel_bias == std::array<double, 2>{0.98, 1.02});
  CHECK(s.robot.motion_error.wheel_noise == 0.05);
  CHECK(s.robot.motion_error.period == 1.5);
  CHECK(s.robot.motion_error.odometry == std::array<double, 2>{0.01, 0.02});
  CHECK(s.planner.mode == "holonomic");
  CHECK(s.planner.population == 7);
  CHECK(s.planner.cycles.sensing_hz == 10.0);
  CHECK(s.planner.cycles.planning_hz == 30.0);
  CHECK(s.sim.physics_hz == 200.0);
  CHECK_FALSE(s.sim.stop_on_collision);
}

TEST_CASE("shapes: octagon, circle, box, polygon", "[scenario]") {
  const auto robot_shape = [](const std::string& shape) {
    return loads("name: t\nworld: {size: [4, 4]}\nrobot: {shape: " + shape + ", start: [1, 1, 0], goal: [3, 3]}\n")
        .robot.shape;
  };
  Shape s = robot_shape("{octagon: 0.25}");
  CHECK(s.kind == Shape::Kind::octagon);
  CHECK(s.radius == 0.25);
  s = robot_shape("{circle: 0.15}");
  CHECK(s.kind == Shape::Kind::circle);
  CHECK(s.radius == 0.15);
  s = robot_shape("{box: [0.4, 0.3]}");
  CHECK(s.kind == Shape::Kind::box);
  CHECK(s.box == std::array<double, 2>{0.4, 0.3});
  s = robot_shape("{polygon: [[0, 0], [0.3, 0], [0.3, 0.2], [0, 0.2]]}");
  CHECK(s.kind == Shape::Kind::polygon);
  CHECK(s.polygon.size() == 4);
  CHECK(s.polygon[2] == Vec2(0.3, 0.2));
}

TEST_CASE("obstacles take the robot's shape and limits unless they give their own", "[scenario]") {
  const Scenario s = loads(
      "name: t\n"
      "world: {size: [4, 4]}\n"
      "robot:\n"
      "  shape: {circle: 0.3}\n"
      "  start: [1, 1, 0]\n"
      "  goal: [3, 3]\n"
      "  limits: {v: 0.5, a: 2}\n"
      "obstacles:\n"
      "  - name: plain\n"
      "    start: [3, 1, 0]\n"
      "  - name: partial\n"
      "    start: [2.5, 3, 0]\n"
      "    limits: {w: 1.0}\n"
      "  - name: own\n"
      "    shape: {box: [0.4, 0.2]}\n"
      "    start: [1, 3, 0]\n"
      "    limits: {v: 0.1, w: 0.2, a: 0.3, alpha: 0.4, min_radius: 0.5}\n");
  REQUIRE(s.obstacles.size() == 3);
  const ObstacleSpec& plain = s.obstacles[0];
  CHECK(plain.name == "plain");
  CHECK(plain.shape.kind == Shape::Kind::circle);
  CHECK(plain.shape.radius == 0.3);
  CHECK(plain.limits.v == 0.5);
  CHECK(plain.limits.w == 0.785398);
  CHECK(plain.limits.a == 2.0);
  CHECK(plain.limits.alpha == 1.570796);
  CHECK(plain.limits.min_radius == 0.21);
  CHECK_FALSE(plain.is_static);
  CHECK_FALSE(plain.repeat);
  CHECK(plain.script.empty());
  CHECK(plain.mark.line == 9);
  CHECK(plain.mark.column == 5);

  const ObstacleSpec& partial = s.obstacles[1];
  CHECK(partial.shape.kind == Shape::Kind::circle);
  CHECK(partial.limits.w == 1.0);
  CHECK(partial.limits.v == 0.5);
  CHECK(partial.limits.a == 2.0);

  const ObstacleSpec& own = s.obstacles[2];
  CHECK(own.shape.kind == Shape::Kind::box);
  CHECK(own.shape.box == std::array<double, 2>{0.4, 0.2});
  CHECK(own.limits.v == 0.1);
  CHECK(own.limits.w == 0.2);
  CHECK(own.limits.a == 0.3);
  CHECK(own.limits.alpha == 0.4);
  CHECK(own.limits.min_radius == 0.5);
}

TEST_CASE("every script step", "[scenario]") {
  const Scenario s = loads(kBase +
                           "obstacles:\n"                                                                     // 4
                           "  - name: o\n"                                                                    // 5
                           "    start: [3, 1, 0]\n"                                                           // 6
                           "    repeat: true\n"                                                               // 7
                           "    script:\n"                                                                    // 8
                           "      - wait: 1.5\n"                                                              // 9
                           "      - straight: {speed: 0.3, time: 2}\n"                                        // 10
                           "      - straight: {speed: -0.1, time: 0.5}\n"                                     // 11
                           "      - turn: {rate: -0.5, time: 1}\n"                                            // 12
                           "      - arc: {speed: 0.2, rate: 0.4, time: 3}\n"                                  // 13
                           "      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}\n"
                           "      - goto: {points: [[2, 2], [3.5, 3.5]], speed: 0.25}\n"                      // 15
                           "      - stop: 2\n"                                                                // 16
                           "      - stop: forever\n"                                                          // 17
                           "  - name: still\n"
                           "    start: [3, 3, 0]\n"
                           "    static: true\n");
  REQUIRE(s.obstacles.size() == 2);
  const auto& o = s.obstacles[0];
  CHECK(o.repeat);
  CHECK_FALSE(o.is_static);
  CHECK(s.obstacles[1].is_static);
  CHECK(s.obstacles[1].script.empty());
  REQUIRE(o.script.size() == 9);
  using K = ScriptStep::Kind;
  const auto& st = o.script;
  CHECK(st[0].kind == K::wait);
  CHECK(st[0].time == 1.5);
  CHECK(st[0].mark.line == 9);
  CHECK(st[0].mark.column == 9);
  CHECK(st[1].kind == K::straight);
  CHECK(st[1].speed == 0.3);
  CHECK(st[1].time == 2.0);
  CHECK(st[1].mark.line == 10);
  CHECK(st[2].speed == -0.1);
  CHECK(st[2].time == 0.5);
  CHECK(st[3].kind == K::turn);
  CHECK(st[3].rate == -0.5);
  CHECK(st[3].time == 1.0);
  CHECK(st[4].kind == K::arc);
  CHECK(st[4].speed == 0.2);
  CHECK(st[4].rate == 0.4);
  CHECK(st[4].time == 3.0);
  CHECK(st[5].kind == K::s_motion);
  CHECK(st[5].speed_range == std::array<double, 2>{0.28, 0.33});
  CHECK(st[5].rate_range == std::array<double, 2>{0.64, 0.8});
  CHECK(st[5].switch_range == std::array<double, 2>{2.0, 3.0});
  CHECK(st[5].time == 40.0);
  CHECK(st[6].kind == K::go_to);
  REQUIRE(st[6].points.size() == 2);
  CHECK(st[6].points[0] == Vec2(2.0, 2.0));
  CHECK(st[6].points[1] == Vec2(3.5, 3.5));
  CHECK(st[6].speed == 0.25);
  CHECK(st[7].kind == K::stop);
  CHECK(st[7].time == 2.0);
  CHECK(st[8].kind == K::stop);
  CHECK(std::isinf(st[8].time));
}

TEST_CASE("YAML forms: block and flow, comments, anchors, CRLF, quoted text", "[scenario]") {
  const Scenario s = loads(
      "# a comment\r\n"
      "name: \"quoted-name\"\r\n"
      "description: |\r\n"
      "  two [ lines\r\n"
      "  with 'quotes\r\n"
      "world:\r\n"
      "  size: [4, 4]   # metres\r\n"
      "robot:\r\n"
      "  start: [1, 1, 0]\r\n"
      "  goal: [3, 3]\r\n"
      "  limits: &lim {v: 0.25}\r\n"
      "obstacles:\r\n"
      "  - {name: a, start: [3, 1, 0], limits: *lim}\r\n");
  CHECK(s.name == "quoted-name");
  CHECK(s.description == "two [ lines\nwith 'quotes\n");
  REQUIRE(s.obstacles.size() == 1);
  CHECK(s.obstacles[0].limits.v == 0.25);
}

TEST_CASE("an empty optional block means its default", "[scenario]") {
  const Scenario s = loads("name: t\n"
                           "world: {size: [4, 4]}\n"
                           "robot:\n"
                           "  start: [1, 1, 0]\n"
                           "  goal: [3, 3]\n"
                           "  limits:\n"
                           "  motion_error: ~\n"
                           "obstacles:\n"
                           "  - name: o\n"
                           "    start: [3, 1, 0]\n"
                           "    limits:\n"
                           "    script:\n"
                           "#  - wait: 1\n"
                           "planner:\n"
                           "sim:\n");
  CHECK(s.robot.limits.v == 0.33);
  CHECK(s.robot.motion_error.period == 0.5);
  REQUIRE(s.obstacles.size() == 1);
  CHECK(s.obstacles[0].script.empty());
  CHECK(s.obstacles[0].limits.v == 0.33);
  CHECK(s.planner.population == 3);
  CHECK(s.sim.physics_hz == 100.0);
  CHECK(loads(kBase + "obstacles:\n# - {name: a, start: [3, 1, 0]}\n").obstacles.empty());
  // Required blocks and values may not be empty.
  CHECK_ERROR(only_error("name: t\nworld:\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"), "t.yaml", 2, 1,
              "world: expected a map with size, walls, margin, got an empty value");
}

// ---- errors, one class at a time ----

TEST_CASE("unknown keys are named with the keys allowed there", "[scenario][errors]") {
  CHECK_ERROR(only_error(kBase + "colour: red\n"), "t.yaml", 4, 1,
              "unknown key 'colour' in the top level (allowed: name, description, seed, duration, world, robot, "
              "obstacles, planner, sim, hostile, bridge)");
  CHECK_ERROR(only_error("name: t\n"
                         "world: {size: [4, 4]}\n"
                         "robot:\n"
                         "  start: [1, 1, 0]\n"
                         "  goal: [3, 3]\n"
                         "  limits:\n"
                         "    v: 0.3\n"
                         "    vmax: 1\n"),
              "t.yaml", 8, 5, "unknown key 'vmax' in robot.limits (allowed: v, w, a, alpha, min_radius)");
  CHECK_ERROR(only_error(kBase + "planner: {populaton: 3}\n"), "t.yaml", 4, 11,
              "unknown key 'populaton' in planner (did you mean 'population'? allowed: mode, profile, population, sensing_hz");
  CHECK_ERROR(only_error(kBase + "sim: {hz: 3}\n"), "t.yaml", 4, 7,
              "unknown key 'hz' in sim (allowed: physics_hz, stop_on_collision)");
  CHECK_ERROR(only_error(kBase +
                         "obstacles:\n"
                         "  - {name: o, start: [3, 1, 0], speed: 1}\n"),
              "t.yaml", 5, 33, "unknown key 'speed' in obstacles.0 (allowed: name, shape, start, static, limits, script, repeat)");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {shape: {hexagon: 1}, start: [1, 1, 0], goal: [3, 3]}\n"),
              "t.yaml", 3, 17, "unknown key 'hexagon' in robot.shape (allowed: octagon, circle, box, polygon)");
}

TEST_CASE("unknown keys close to a known one get a suggestion", "[scenario][errors]") {
  CHECK_ERROR(only_error(kBase + "durration: 5\n"), "t.yaml", 4, 1,
              "unknown key 'durration' in the top level (did you mean 'duration'? allowed: name,");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4], wall: true}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"),
              "t.yaml", 2, 23, "unknown key 'wall' in world (did you mean 'walls'? allowed: size, walls, margin)");
  // Nothing close: no suggestion.
  CHECK(only_error(kBase + "colour: 5\n").message.find("did you mean") == std::string::npos);
  CHECK(only_error(kBase + std::string(5000, 'k') + ": 5\n").message.find("did you mean") == std::string::npos);
}

TEST_CASE("wrong types", "[scenario][errors]") {
  CHECK_ERROR(only_error("name: t\nseed: abc\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"),
              "t.yaml", 2, 7, "seed: expected a non-negative integer, got 'abc'");
  CHECK_ERROR(only_error(kBase + "duration: [1]\n"), "t.yaml", 4, 11, "duration: expected a number, got a list");
  CHECK_ERROR(only_error(kBase + "duration: \"60\"\n"), "t.yaml", 4, 11,
              "duration: expected a number, got the string '60'");
  CHECK_ERROR(only_error("name: t\nworld: {size: 4}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"), "t.yaml", 2, 15,
              "world.size: expected a size [w, h], got '4'");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4], walls: yes}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"),
              "t.yaml", 2, 30, "world.walls: expected true or false, got 'yes'");
  CHECK_ERROR(only_error(kBase + "description: [a]\n"), "t.yaml", 4, 14, "description: expected text, got a list");
  CHECK_ERROR(only_error("name: t\n"
                         "world: {size: [4, 4]}\n"
                         "robot:\n"
                         "  start: [1, 1, 0]\n"
                         "  goal: [3, 3]\n"
                         "  wheel_base:\n"),
              "t.yaml", 6, 3, "robot.wheel_base: expected a number, got an empty value");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1], goal: [3, 3]}\n"), "t.yaml", 3, 16,
              "robot.start: expected a pose [x, y, theta], got 2 items");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3, 0, 1]}\n"), "t.yaml",
              3, 33, "robot.goal: expected a position [x, y] or a pose [x, y, theta], got 4 items");
  CHECK_ERROR(only_error(kBase + "planner: {population: 2.5}\n"), "t.yaml", 4, 23,
              "planner.population: expected an integer, got '2.5'");
  CHECK_ERROR(only_error(kBase + "obstacles: {a: 1}\n"), "t.yaml", 4, 12,
              "obstacles: expected a list of obstacles, got a map");
  CHECK_ERROR(only_error("name: t\nworld: [4, 4]\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"), "t.yaml", 2, 8,
              "world: expected a map with size, walls, margin, got a list");
  CHECK_ERROR(only_error(kBase + "sim: {stop_on_collision: 1}\n"), "t.yaml", 4, 26,
              "sim.stop_on_collision: expected true or false, got '1'");
}

TEST_CASE("non-finite numbers", "[scenario][errors]") {
  CHECK_ERROR(only_error(kBase + "duration: .inf\n"), "t.yaml", 4, 11, "duration: must be a finite number, got '.inf'");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, .nan]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"), "t.yaml", 2,
              19, "world.size.1: must be a finite number, got '.nan'");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, -.inf], goal: [3, 3]}\n"), "t.yaml", 3,
              23, "robot.start.2: must be a finite number, got '-.inf'");
  CHECK_ERROR(only_error(kBase + "duration: 1e999\n"), "t.yaml", 4, 11, "duration: number out of range: '1e999'");
}

TEST_CASE("negative or zero limits, sizes, radii, durations and rates", "[scenario][errors]") {
  const std::string head = "name: t\nworld: {size: [4, 4]}\nrobot:\n  start: [1, 1, 0]\n  goal: [3, 3]\n";
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3], limits: {v: 0}}\n"),
              "t.yaml", 3, 53, "robot.limits.v: must be > 0, got 0");
  CHECK_ERROR(only_error(head + "  limits: {min_radius: -0.1}\n"), "t.yaml", 6, 24,
              "robot.limits.min_radius: must be > 0, got -0.1");
  CHECK_ERROR(only_error(head + "  goal_tolerance: 0\n"), "t.yaml", 6, 19, "robot.goal_tolerance: must be > 0, got 0");
  CHECK_ERROR(only_error(head + "  wheel_base: -0.2\n"), "t.yaml", 6, 15, "robot.wheel_base: must be > 0, got -0.2");
  CHECK_ERROR(only_error(head + "  motion_error: {period: 0}\n"), "t.yaml", 6, 26,
              "robot.motion_error.period: must be > 0, got 0");
  CHECK_ERROR(only_error(head + "  motion_error: {wheel_noise: -0.1}\n"), "t.yaml", 6, 31,
              "robot.motion_error.wheel_noise: must be >= 0, got -0.1");
  CHECK_ERROR(only_error(head + "  motion_error: {wheel_bias: [1, 0]}\n"), "t.yaml", 6, 34,
              "robot.motion_error.wheel_bias.1: must be > 0, got 0");
  CHECK_ERROR(only_error(head + "  motion_error: {odometry: [-1, 0]}\n"), "t.yaml", 6, 29,
              "robot.motion_error.odometry.0: must be >= 0, got -1");
  CHECK_ERROR(only_error("name: t\nworld: {size: [0, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"), "t.yaml", 2, 16,
              "world.size.0: must be > 0, got 0");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4], margin: -1}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"),
              "t.yaml", 2, 31, "world.margin: must be >= 0, got -1");
  CHECK_ERROR(only_error(kBase + "duration: 0\n"), "t.yaml", 4, 11, "duration: must be > 0, got 0");
  CHECK_ERROR(only_error(kBase + "sim: {physics_hz: 0}\n"), "t.yaml", 4, 19,
              "sim.physics_hz: must be between 1 and 100000, got 0");

  const std::string shaped = "name: t\nworld: {size: [4, 4]}\nrobot:\n";
  const std::string tail = "  start: [1, 1, 0]\n  goal: [3, 3]\n";
  CHECK_ERROR(only_error(shaped + "  shape: {octagon: 0}\n" + tail), "t.yaml", 4, 20,
              "robot.shape.octagon: must be > 0, got 0");
  CHECK_ERROR(only_error(shaped + "  shape: {octagon: 0.005}\n" + tail), "t.yaml", 4, 20,
              "robot.shape.octagon: must be at least 0.01 m, got 0.005");
  CHECK_ERROR(only_error(shaped + "  shape: {circle: -1}\n" + tail), "t.yaml", 4, 19,
              "robot.shape.circle: must be > 0, got -1");
  CHECK_ERROR(only_error(shaped + "  shape: {box: [1, 0]}\n" + tail), "t.yaml", 4, 20,
              "robot.shape.box.1: must be > 0, got 0");
  CHECK_ERROR(only_error(shaped + "  shape: {}\n" + tail), "t.yaml", 4, 10,
              "robot.shape: a shape has exactly one of octagon, circle, box, polygon");

  const std::string scripted = kBase + "obstacles:\n  - name: o\n    start: [3, 1, 0]\n    script:\n";
  CHECK_ERROR(only_error(scripted + "      - wait: 0\n"), "t.yaml", 8, 15, "obstacles.0.script.0.wait: must be > 0, got 0");
  CHECK_ERROR(only_error(scripted + "      - straight: {speed: 0.3, time: -1}\n"), "t.yaml", 8, 38,
              "obstacles.0.script.0.straight.time: must be > 0, got -1");
  CHECK_ERROR(only_error(scripted + "      - stop: 0\n"), "t.yaml", 8, 15, "obstacles.0.script.0.stop: must be > 0, got 0");
  CHECK_ERROR(only_error(scripted + "      - goto: {points: [[2, 2]], speed: 0}\n"), "t.yaml", 8, 41,
              "obstacles.0.script.0.goto.speed: must be > 0, got 0");
  CHECK_ERROR(only_error(scripted + "      - s_motion: {speed: [0.2, 0.3], rate: [-0.5, 0.8], switch: [2, 3], time: 9}\n"),
              "t.yaml", 8, 46, "obstacles.0.script.0.s_motion.rate.0: must be >= 0, got -0.5");
  CHECK_ERROR(only_error(scripted + "      - s_motion: {speed: [0.2, 0.3], rate: [0.5, 0.8], switch: [0, 3], time: 9}\n"),
              "t.yaml", 8, 66, "obstacles.0.script.0.s_motion.switch.0: must be > 0, got 0");
}

TEST_CASE("polygons must be convex, counter-clockwise, 3 to 8 vertices", "[scenario][errors]") {
  const auto poly = [](const std::string& vertices) {
    return only_error("name: t\nworld: {size: [4, 4]}\nrobot:\n  shape: {polygon: " + vertices +
                      "}\n  start: [1, 1, 0]\n  goal: [3, 3]\n");
  };
  // "  shape: {polygon: " is 19 characters: the list starts in column 20.
  CHECK_ERROR(poly("[[0, 0], [1, 0], [0.2, 0.2], [0, 1]]"), "t.yaml", 4, 37,
              "robot.shape.polygon: not convex (vertex 2 does not turn left)");
  CHECK_ERROR(poly("[[0, 0], [0.5, 0], [1, 0], [0, 1]]"), "t.yaml", 4, 29,
              "robot.shape.polygon: not convex (vertex 1 does not turn left)");
  CHECK_ERROR(poly("[[0, 0], [0, 0.3], [0.3, 0]]"), "t.yaml", 4, 20,
              "robot.shape.polygon: vertices are clockwise; list them counter-clockwise");
  CHECK_ERROR(poly("[[0, 0], [0.3, 0]]"), "t.yaml", 4, 20,
              "robot.shape.polygon: expected 3 to 8 vertices [[x, y], ...], got 2 vertices");
  // A regular 9-gon of radius 0.2.
  CHECK_ERROR(poly("[[0.2, 0], [0.153, 0.129], [0.035, 0.197], [-0.1, 0.173], [-0.188, 0.068], [-0.188, -0.068], "
                   "[-0.1, -0.173], [0.035, -0.197], [0.153, -0.129]]"),
              "t.yaml", 4, 20, "got 9 vertices");
  // A pentagram turns left at every vertex but winds twice around its centre.
  CHECK_ERROR(poly("[[0, 0.2], [-0.1176, -0.1618], [0.1902, 0.0618], [-0.1902, 0.0618], [0.1176, -0.1618]]"), "t.yaml",
              4, 20, "robot.shape.polygon: not convex (the outline crosses itself)");
  CHECK_ERROR(poly("[[0, 0], [0.005, 0], [0, 0.3]]"), "t.yaml", 4, 29,
              "robot.shape.polygon: vertices 0 and 1 are closer than 0.01 m");
  CHECK_ERROR(poly("[[0, 0], [0.3, 0], [0.3]]"), "t.yaml", 4, 39, "robot.shape.polygon.2: expected a vertex [x, y], got 1 items");
}

TEST_CASE("duplicate obstacle names and duplicate keys", "[scenario][errors]") {
  CHECK_ERROR(only_error(kBase +
                         "obstacles:\n"
                         "  - {name: a, start: [3, 1, 0]}\n"
                         "  - {name: a, start: [3, 2, 0]}\n"),
              "t.yaml", 6, 12, "obstacles.1.name: duplicate obstacle name 'a'");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4], size: [5, 5]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"),
              "t.yaml", 2, 23, "duplicate key 'size' (first at line 2)");
  CHECK_ERROR(only_error("name: t\n"
                         "world: {size: [4, 4]}\n"
                         "robot:\n"
                         "  start: [1, 1, 0]\n"
                         "  goal: [3, 3]\n"
                         "  start: [2, 2, 0]\n"),
              "t.yaml", 6, 3, "duplicate key 'start' (first at line 4)");
}

TEST_CASE("names: the scenario's cannot escape a folder, obstacles' cannot break a trace", "[scenario][errors]") {
  const std::string rest = "world: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n";
  CHECK_ERROR(only_error("name: Paper\n" + rest), "t.yaml", 1, 7, "name: 'Paper' must match [a-z0-9_-]+");
  CHECK_ERROR(only_error("name: ../x\n" + rest), "t.yaml", 1, 7, "name: '../x' must match [a-z0-9_-]+");
  CHECK_ERROR(only_error("name: \"a/b\"\n" + rest), "t.yaml", 1, 7, "must match [a-z0-9_-]+");
  CHECK_ERROR(only_error("name: \"\"\n" + rest), "t.yaml", 1, 7, "must match [a-z0-9_-]+");
  CHECK_ERROR(only_error("name: " + std::string(65, 'a') + "\n" + rest), "t.yaml", 1, 7, "at most 64 characters");
  CHECK_ERROR(only_error(rest), "t.yaml", 1, 1, "missing required key 'name' in the top level");
  CHECK_ERROR(only_error(kBase + "obstacles:\n  - {name: 'a,b', start: [3, 1, 0]}\n"), "t.yaml", 5, 12,
              "obstacles.0.name: 'a,b' must match [A-Za-z0-9_-]+");
  CHECK_ERROR(only_error(kBase + "obstacles:\n  - {name: robot, start: [3, 1, 0]}\n"), "t.yaml", 5, 12,
              "and not be 'robot'");
}

TEST_CASE("seed: a non-negative 64-bit integer", "[scenario][errors]") {
  const std::string rest = "world: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n";
  CHECK(loads("name: t\nseed: 0\n" + rest).seed == 0);
  CHECK(loads("name: t\nseed: 12345678901234\n" + rest).seed == 12345678901234ull);
  CHECK_ERROR(only_error("name: t\nseed: -1\n" + rest), "t.yaml", 2, 7, "seed: must be a non-negative integer, got '-1'");
  CHECK_ERROR(only_error("name: t\nseed: 1.5\n" + rest), "t.yaml", 2, 7, "seed: expected a non-negative integer, got '1.5'");
  CHECK_ERROR(only_error("name: t\nseed: 18446744073709551616\n" + rest), "t.yaml", 2, 7,
              "seed: must be at most 18446744073709551615");
  CHECK_ERROR(only_error("name: t\nseed: \"3\"\n" + rest), "t.yaml", 2, 7, "got the string '3'");
}

TEST_CASE("required keys", "[scenario][errors]") {
  CHECK_ERROR(only_error("name: t\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"), "t.yaml", 1, 1,
              "missing required key 'world' in the top level");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\n"), "t.yaml", 1, 1, "missing required key 'robot' in the top level");
  CHECK_ERROR(only_error("name: t\nworld: {walls: true}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"), "t.yaml", 2, 8,
              "missing required key 'size' in world");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {goal: [3, 3]}\n"), "t.yaml", 3, 8,
              "missing required key 'start' in robot");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0]}\n"), "t.yaml", 3, 8,
              "missing required key 'goal' in robot");
  CHECK_ERROR(only_error(kBase + "obstacles:\n  - {start: [3, 1, 0]}\n"), "t.yaml", 5, 5,
              "missing required key 'name' in obstacles.0");
  CHECK_ERROR(only_error(kBase + "obstacles:\n  - {name: o}\n"), "t.yaml", 5, 5,
              "missing required key 'start' in obstacles.0");
  CHECK_ERROR(only_error(kBase + "obstacles:\n  - name: o\n    start: [3, 1, 0]\n    script:\n      - straight: {speed: 1}\n"),
              "t.yaml", 8, 19, "missing required key 'time' in obstacles.0.script.0.straight");
}

TEST_CASE("script steps: one key each, known, well-formed", "[scenario][errors]") {
  const std::string scripted = kBase + "obstacles:\n  - name: o\n    start: [3, 1, 0]\n    script:\n";
  CHECK_ERROR(only_error(scripted + "      - {wait: 1, stop: 2}\n"), "t.yaml", 8, 9,
              "obstacles.0.script.0: a step is a map with one key, one of wait, straight, turn, arc, s_motion, goto, "
              "stop; got wait, stop");
  CHECK_ERROR(only_error(scripted + "      - jump: 1\n"), "t.yaml", 8, 9,
              "unknown key 'jump' in obstacles.0.script.0 (allowed: wait, straight, turn, arc, s_motion, goto, stop)");
  CHECK_ERROR(only_error(scripted + "      - 3\n"), "t.yaml", 8, 9, "a step is a map with one key");
  CHECK_ERROR(only_error(scripted + "      - stop: never\n"), "t.yaml", 8, 15,
              "obstacles.0.script.0.stop: expected a time in seconds or 'forever', got 'never'");
  CHECK_ERROR(only_error(scripted + "      - turn: {rate: 1, time: 2, extra: 1}\n"), "t.yaml", 8, 34,
              "unknown key 'extra' in obstacles.0.script.0.turn (allowed: rate, time)");
  CHECK_ERROR(only_error(scripted + "      - arc: 3\n"), "t.yaml", 8, 14,
              "obstacles.0.script.0.arc: expected a map of speed, rate, time, got '3'");
  CHECK_ERROR(only_error(kBase + "obstacles:\n  - {name: o, start: [3, 1, 0], script: {wait: 1}}\n"), "t.yaml", 5, 41,
              "obstacles.0.script: expected a list of steps, got a map");
}

TEST_CASE("s_motion ranges need min <= max, goto needs points", "[scenario][errors]") {
  const std::string scripted = kBase + "obstacles:\n  - name: o\n    start: [3, 1, 0]\n    script:\n";
  CHECK_ERROR(only_error(scripted + "      - s_motion: {speed: [0.33, 0.28], rate: [0.6, 0.8], switch: [2, 3], time: 10}\n"),
              "t.yaml", 8, 27, "obstacles.0.script.0.s_motion.speed: min 0.33 is greater than max 0.28");
  CHECK_ERROR(only_error(scripted + "      - s_motion: {speed: [0.28, 0.33], rate: [0.8, 0.6], switch: [2, 3], time: 10}\n"),
              "t.yaml", 8, 47, "obstacles.0.script.0.s_motion.rate: min 0.8 is greater than max 0.6");
  CHECK_ERROR(only_error(scripted + "      - s_motion: {speed: [0.28, 0.33], rate: [0.6, 0.8], switch: [3, 2], time: 10}\n"),
              "t.yaml", 8, 67, "obstacles.0.script.0.s_motion.switch: min 3 is greater than max 2");
  CHECK_ERROR(only_error(scripted + "      - goto: {points: [], speed: 0.3}\n"), "t.yaml", 8, 24,
              "obstacles.0.script.0.goto.points: expected at least one point [[x, y], ...], got no points");
  CHECK_ERROR(only_error(scripted + "      - goto: {speed: 0.3}\n"), "t.yaml", 8, 15,
              "missing required key 'points' in obstacles.0.script.0.goto");
}

TEST_CASE("a static obstacle has no script", "[scenario][errors]") {
  CHECK_ERROR(only_error(kBase +
                         "obstacles:\n"
                         "  - name: s\n"
                         "    start: [3, 1, 0]\n"
                         "    static: true\n"
                         "    script: [{wait: 1}]\n"),
              "t.yaml", 8, 5, "obstacles.0.script: a static obstacle has no script");
}

TEST_CASE("planner: mode and every value within its ParamInfo range", "[scenario][errors]") {
  CHECK_ERROR(only_error(kBase + "planner: {mode: fast}\n"), "t.yaml", 4, 17,
              "planner.mode: unknown mode 'fast' (one of hybrid, holonomic, direct, ompl, oracle, dwa)");
  CHECK_ERROR(only_error(kBase + "planner: {population: 0}\n"), "t.yaml", 4, 23,
              "planner.population: must be an integer between 1 and 1024, got '0'");
  CHECK_ERROR(only_error(kBase + "planner: {population: 1025}\n"), "t.yaml", 4, 23,
              "planner.population: must be an integer between 1 and 1024, got '1025'");
  CHECK_ERROR(only_error(kBase + "planner: {sensing_hz: 0}\n"), "t.yaml", 4, 23,
              "planner.sensing_hz: must be between 0.001 and 10000, got 0");
  CHECK(loads(kBase + "planner: {mode: direct}\n").planner.mode == "direct");

  // Every key of for_each_param is read, and refused outside its range, also keys added later.
  planner::PlannerParams defaults;
  planner::for_each_param(defaults, [&](const planner::ParamInfo& info, auto& field) {
    using T = std::decay_t<decltype(field)>;
    const std::string key = std::string("planner.") + info.key;
    INFO(key);
    if constexpr (std::is_same_v<T, bool>) {
      const Scenario s = loads(kBase, {key + "=" + (field ? "false" : "true")});
      planner::PlannerParams p = s.planner;
      bool seen = false;
      planner::for_each_param(p, [&](const planner::ParamInfo& i, auto& f) {
        if constexpr (std::is_same_v<std::decay_t<decltype(f)>, bool>)
          if (std::string(i.key) == info.key) seen = f != field;
      });
      CHECK(seen);
      CHECK_ERROR(only_error(kBase, {key + "=3"}), "--set", 1, static_cast<int>(key.size()) + 2, "expected true or false");
    } else {
      const double lo = info.min;
      char buf[64];
      std::snprintf(buf, sizeof buf, std::is_same_v<T, int> ? "%.0f" : "%.17g", lo);
      const Scenario s = loads(kBase, {key + "=" + buf});
      planner::PlannerParams p = s.planner;
      double got = -1.0;
      planner::for_each_param(p, [&](const planner::ParamInfo& i, auto& f) {
        if (std::string(i.key) == info.key) got = static_cast<double>(f);
      });
      CHECK(got == lo);
      std::snprintf(buf, sizeof buf, "%.17g", lo >= 1 ? lo - 1 : (lo > 0 ? lo / 2 : lo - 1));
      if constexpr (std::is_same_v<T, int>) std::snprintf(buf, sizeof buf, "%.0f", lo - 1);
      CHECK_ERROR(only_error(kBase, {key + "=" + buf}), "--set", 1, static_cast<int>(key.size()) + 2,
                  std::string("planner.") + info.key + ": must be");
      if (std::isfinite(info.max)) {
        std::snprintf(buf, sizeof buf, "%.17g", info.max * 2 + 1);
        CHECK_ERROR(only_error(kBase, {key + "=" + buf}), "--set", 1, static_cast<int>(key.size()) + 2, ": must be");
      }
    }
  });
}

TEST_CASE("starts and goals outside the world", "[scenario][errors]") {
  const auto robot = [](const std::string& start, const std::string& goal, const std::string& world = "{size: [4, 4]}") {
    return "name: t\nworld: " + world + "\nrobot:\n  start: " + start + "\n  goal: " + goal + "\n";
  };
  CHECK_ERROR(only_error(robot("[5, 1, 0]", "[3, 3]")), "t.yaml", 4, 10,
              "robot.start: (5, 1) is outside the world [0, 4] x [0, 4]");
  CHECK_ERROR(only_error(robot("[1, 1, 0]", "[3, 4.5]")), "t.yaml", 5, 9,
              "robot.goal: (3, 4.5) is outside the world [0, 4] x [0, 4]");
  CHECK_ERROR(only_error(robot("[1, 1, 0]", "[-0.001, 2]")), "t.yaml", 5, 9, "is outside the world");
  // The region is closed; the footprint may reach into the margin.
  CHECK(loads(robot("[0, 0, 0]", "[4, 4]")).robot.goal == Vec2(4.0, 4.0));
  // Without margin, the footprint must lie in the region itself.
  CHECK_ERROR(only_error(robot("[0, 1, 0]", "[3, 3]", "{size: [4, 4], margin: 0}")), "t.yaml", 4, 10,
              "robot.start: the robot's footprint [-0.184776, 0.184776] x [0.815224, 1.18478] reaches outside the world "
              "grown by its margin [0, 4] x [0, 4]");
  // With walls, too.
  CHECK_ERROR(only_error(robot("[0.1, 1, 0]", "[3, 3]", "{size: [4, 4], walls: true}")), "t.yaml", 4, 10,
              "robot.start: the robot overlaps the walls at the start");
  CHECK(loads(robot("[0.184777, 1, 0]", "[3, 3]", "{size: [4, 4], walls: true}")).world.walls);

  const auto obstacle = [](const std::string& start, const std::string& world = "{size: [4, 4]}") {
    return "name: t\nworld: " + world + "\nrobot: {start: [1, 1, 0], goal: [3, 3]}\nobstacles:\n  - name: o\n    start: " +
           start + "\n";
  };
  // "    start: " is 11 characters.
  CHECK_ERROR(only_error(obstacle("[5.5, 1, 0]")), "t.yaml", 6, 12,
              "obstacles.0.start: (5.5, 1) is outside the world grown by its margin [-1, 5] x [-1, 5]");
  CHECK(loads(obstacle("[4.8, 1, 0]")).obstacles[0].start.x == 4.8);
  CHECK_ERROR(only_error(obstacle("[4.9, 1, 0]")), "t.yaml", 6, 12,
              "obstacles.0.start: obstacle 'o''s footprint [4.71522, 5.08478] x [0.815224, 1.18478] reaches outside "
              "the world grown by its margin [-1, 5] x [-1, 5]");
  CHECK_ERROR(only_error(obstacle("[3.9, 1, 0]", "{size: [4, 4], walls: true}")), "t.yaml", 6, 12,
              "obstacle 'o' overlaps the walls at the start");

  const std::string go = "name: t\nworld: {size: [4, 4]%s}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\nobstacles:\n"
                         "  - name: o\n    start: [3, 1, 0]\n    script:\n      - goto: {points: [[2, 2], [%s]], speed: 0.3}\n";
  const auto goto_at = [&](const std::string& walls, const std::string& point) {
    char buf[512];
    std::snprintf(buf, sizeof buf, go.c_str(), walls.c_str(), point.c_str());
    return std::string(buf);
  };
  // "      - goto: {points: [[2, 2], " is 32 characters.
  CHECK_ERROR(only_error(goto_at("", "5.5, 2")), "t.yaml", 8, 33,
              "obstacles.0.script.0.goto.points.1: (5.5, 2) is outside the world grown by its margin [-1, 5] x [-1, 5]");
  CHECK(loads(goto_at("", "4.5, 2")).obstacles[0].script[0].points[1] == Vec2(4.5, 2.0));
  CHECK_ERROR(only_error(goto_at(", walls: true", "4.5, 2")), "t.yaml", 8, 33,
              "obstacles.0.script.0.goto.points.1: (4.5, 2) is outside the walled world [0, 4] x [0, 4]");
}

TEST_CASE("bodies overlapping at the start", "[scenario][errors]") {
  const auto with = [](const std::string& robot_shape, const std::string& obstacles) {
    return "name: t\nworld: {size: [4, 4]}\nrobot: {shape: " + robot_shape +
           ", start: [1, 1, 0], goal: [3, 3]}\nobstacles:\n" + obstacles;
  };
  // Two octagons of R = 0.2 face each other with flat faces: they touch at 2 R cos(22.5 deg) = 0.369552.
  CHECK_ERROR(only_error(with("{octagon: 0.2}", "  - name: o\n    start: [1.369, 1, 0]\n")), "t.yaml", 6, 12,
              "obstacles.0.start: obstacle 'o' overlaps the robot at the start");
  CHECK(loads(with("{octagon: 0.2}", "  - name: o\n    start: [1.370, 1, 0]\n")).obstacles.size() == 1);
  // Turned by 22.5 deg, the obstacle points a vertex at the robot's face: 0.184776 + 0.2 = 0.384776.
  CHECK_ERROR(only_error(with("{octagon: 0.2}", "  - name: o\n    start: [1.38, 1, 0.392699]\n")), "t.yaml", 6, 12,
              "overlaps the robot");
  CHECK(loads(with("{octagon: 0.2}", "  - name: o\n    start: [1.39, 1, 0.392699]\n")).obstacles.size() == 1);
  // Circles: 0.2 + 0.2.
  CHECK_ERROR(only_error(with("{circle: 0.2}", "  - name: o\n    start: [1.39, 1, 0]\n")), "t.yaml", 6, 12,
              "overlaps the robot");
  CHECK(loads(with("{circle: 0.2}", "  - name: o\n    start: [1.41, 1, 0]\n")).obstacles.size() == 1);
  // A circle near a box's corner overlaps it only within the radius of the corner.
  const std::string box = "  - name: b\n    shape: {box: [1, 0.2]}\n    start: [2, 1, 0]\n    static: true\n";
  const std::string circle = "  - name: c\n    shape: {circle: 0.2}\n    start: ";
  CHECK_ERROR(only_error(with("{octagon: 0.2}", box + circle + "[2.64, 1.24, 0]\n")), "t.yaml", 11, 12,
              "obstacles.1.start: obstacle 'c' overlaps obstacle 'b' at the start");
  CHECK(loads(with("{octagon: 0.2}", box + circle + "[2.65, 1.25, 0]\n")).obstacles.size() == 2);
  CHECK_ERROR(only_error(with("{octagon: 0.2}", box + circle + "[2, 1.29, 0]\n")), "t.yaml", 11, 12, "overlaps obstacle 'b'");
  CHECK(loads(with("{octagon: 0.2}", box + circle + "[2, 1.31, 0]\n")).obstacles.size() == 2);
  // Boxes that touch exactly do not overlap.
  CHECK(loads(with("{octagon: 0.2}", "  - {name: a, shape: {box: [0.2, 0.2]}, start: [3, 2, 0]}\n"
                                     "  - {name: b, shape: {box: [0.2, 0.2]}, start: [3.2, 2, 0]}\n"))
            .obstacles.size() == 2);
  CHECK_ERROR(only_error(with("{octagon: 0.2}", "  - {name: a, shape: {box: [0.2, 0.2]}, start: [3, 2, 0]}\n"
                                                "  - {name: b, shape: {box: [0.2, 0.2]}, start: [3.19, 2, 0]}\n")),
              "t.yaml", 6, 48, "obstacles.1.start: obstacle 'b' overlaps obstacle 'a' at the start");
}

TEST_CASE("YAML-level problems: tags, syntax, non-scalar keys, documents", "[scenario][errors]") {
  CHECK_ERROR(only_error("name: t\nseed: !!int 3\nworld: {size: [4, 4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"),
              "t.yaml", 2, 7, "YAML tags such as 'tag:yaml.org,2002:int' are not supported");
  CHECK_ERROR(only_error("name: t\nworld: {size: [4, 4]\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n"), "t.yaml", 3, 1,
              "YAML syntax error: end of map flow not found");
  CHECK_ERROR(only_error(kBase + "? [a, b]\n: 1\n"), "t.yaml", 4, 3, "a map key must be a plain name, not a list");
  CHECK_ERROR(only_error(kBase + "---\nname: u\n"), "t.yaml", 4, 1, "more than one YAML document (---) in one scenario");
  CHECK(loads("---\n" + kBase + "...\n").name == "t");
}

TEST_CASE("all problems are reported in one pass, at most 50", "[scenario][errors]") {
  const LoadResult r = load(
      "name: Bad\n"                                      // 1
      "seed: -1\n"                                       // 2
      "world: {size: [4, 4], walls: maybe}\n"            // 3
      "robot: {start: [1, 1, 0], goal: [9, 9]}\n"        // 4
      "obstacles:\n"                                     // 5
      "  - {name: a, start: [3, 1, 0], static: 2}\n"     // 6
      "planner: {mode: fast}\n");                        // 7
  INFO(all_errors(r));
  REQUIRE(r.errors.size() == 6);
  CHECK(r.errors[0].line == 1);
  CHECK(r.errors[1].line == 2);
  CHECK(r.errors[2].line == 3);
  CHECK(r.errors[3].line == 4);
  CHECK(r.errors[4].line == 6);
  CHECK(r.errors[5].line == 7);

  std::string many = kBase;
  for (int i = 0; i < 100; ++i) many += "k" + std::to_string(i) + ": 1\n";
  const LoadResult m = load(many);
  REQUIRE(m.errors.size() == 50);
  CHECK(m.errors[0].str() == "t.yaml:4:1: unknown key 'k0' in the top level (allowed: name, description, seed, duration, "
                             "world, robot, obstacles, planner, sim, hostile, bridge)");
  CHECK(m.errors[48].line == 52);
  CHECK(m.errors[49].message == "too many errors; stopping after 49");
}

TEST_CASE("too many obstacles", "[scenario][errors]") {
  std::string text = kBase + "obstacles:\n";
  for (int i = 0; i < 1001; ++i) text += "  - {name: o" + std::to_string(i) + ", start: [3, 3, 0]}\n";
  CHECK_ERROR(only_error(text), "t.yaml", 5, 3, "obstacles: 1001 obstacles, at most 1000");
}

TEST_CASE("LoadError::str is FILE:LINE:COLUMN: message", "[scenario]") {
  const LoadError e{"a.yaml", 3, 14, "robot.limits.v: must be > 0, got 0"};
  CHECK(e.str() == "a.yaml:3:14: robot.limits.v: must be > 0, got 0");
}
