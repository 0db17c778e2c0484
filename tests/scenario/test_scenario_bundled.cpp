// The bundled scenarios load and are what their names say; scenarios/README.md documents
// every key, and its planner table is the one planner_params_markdown() generates.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "planner/planner_params.hpp"
#include "sim/scenario/footprint_geometry.hpp"
#include "sim/scenario/format_tree.hpp"
#include "sim/scenario/scenario_docs.hpp"
#include "test_scenario_helpers.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

namespace {

const std::string kDir = std::string(RAMP_SOURCE_DIR) + "/scenarios/";
const std::string kBegin = doc_begin("planner-params");
const std::string kEnd = doc_end("planner-params");

Scenario bundled(const std::string& name) {
  const LoadResult r = load_scenario_file(kDir + name + ".yaml");
  INFO(all_errors(r));
  REQUIRE(r.scenario.has_value());
  return *r.scenario;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every map of the format, from the top level down.
void all_blocks(const format::Block& b, std::vector<const format::Block*>& out) {
  if (std::find(out.begin(), out.end(), &b) != out.end()) return;
  out.push_back(&b);
  for (const auto& e : b.entries)
    if (e.block) all_blocks(*e.block, out);
}

/// The area a body of half-width `half` sweeps driving straight from a to b.
PlacedFootprint swept(const Vec2& a, const Vec2& b, double half) {
  const Vec2 d = (b - a).normalized(), n(-d.y(), d.x());
  PlacedFootprint f;
  f.vertices = {a - n * half, b - n * half, b + n * half, a + n * half};
  return f;
}

/// The robot's straight drive from start to goal (its octagon's faces are 0.2 cos 22.5 deg from the centre).
PlacedFootprint straight_drive(const Scenario& s) {
  return swept(Vec2(s.robot.start.x, s.robot.start.y), s.robot.goal, s.robot.shape.radius * std::cos(kPi / 8));
}

/// Where an obstacle drives straight from its start for `distance` along its heading.
PlacedFootprint obstacle_drive(const ObstacleSpec& o, double distance) {
  const Vec2 a(o.start.x, o.start.y), b = a + distance * Vec2(std::cos(o.start.theta), std::sin(o.start.theta));
  return swept(a, b, o.shape.radius * std::cos(kPi / 8));
}

}  // namespace

TEST_CASE("every file in scenarios/ loads and is named after its file", "[scenario][bundled]") {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string stem = entry.path().stem().string();
    INFO(entry.path().string());
    const Scenario s = bundled(stem);
    CHECK(s.name == stem);
    CHECK_FALSE(s.description.empty());
    names.insert(stem);
  }
  for (const char* required : {"paper-three-dynamic", "paper-one-dynamic", "paper-two-dynamic-one-static", "crossing",
                               "head-on", "corridor", "stop-on-path", "empty", "blocked"})
    CHECK(names.count(required) == 1);
}

TEST_CASE("paper-three-dynamic is the example of SCENARIO_FORMAT.md", "[scenario][bundled]") {
  const Scenario s = bundled("paper-three-dynamic");
  CHECK(s.seed == 1);
  CHECK(s.duration == 60.0);
  CHECK(s.world.size == std::array<double, 2>{3.5, 3.5});
  CHECK_FALSE(s.world.walls);
  CHECK(s.robot.start.x == 0.0);
  CHECK(s.robot.start.y == 0.0);
  CHECK(s.robot.start.theta == 0.785398);
  CHECK(s.robot.goal == Vec2(3.5, 3.5));
  CHECK(s.planner.mode == "hybrid");
  CHECK(s.planner.population == 3);
  REQUIRE(s.obstacles.size() == 3);
  const double starts[3][3] = {{3.5, 3.5, -2.356194}, {0.0, 3.5, -0.785398}, {2.0, 0.0, 2.356194}};
  const double waits[3] = {0.0, 1.5, 3.0}, speeds[3] = {0.33, 0.3, 0.3};
  for (std::size_t i = 0; i < 3; ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    INFO(o.name);
    CHECK(o.name == "ob" + std::to_string(i + 1));
    CHECK(o.start.x == starts[i][0]);
    CHECK(o.start.y == starts[i][1]);
    CHECK(o.start.theta == starts[i][2]);
    const std::size_t first = waits[i] > 0 ? 1 : 0;
    REQUIRE(o.script.size() == first + 2);
    if (first) CHECK(o.script[0].time == waits[i]);
    CHECK(o.script[first].kind == ScriptStep::Kind::straight);
    CHECK(o.script[first].speed == speeds[i]);
    CHECK(o.script[first].time == 2.0);
    const ScriptStep& sm = o.script[first + 1];
    CHECK(sm.kind == ScriptStep::Kind::s_motion);
    CHECK(sm.speed_range == std::array<double, 2>{0.28, 0.33});
    CHECK(sm.rate_range == std::array<double, 2>{0.64, 0.8});
    CHECK(sm.switch_range == std::array<double, 2>{2.0, 3.0});
    CHECK(sm.time == 40.0);
  }
}

TEST_CASE("paper-one-dynamic: one obstacle, straight for 3 s, then S-like", "[scenario][bundled]") {
  const Scenario s = bundled("paper-one-dynamic");
  REQUIRE(s.obstacles.size() == 1);
  const auto& st = s.obstacles[0].script;
  REQUIRE(st.size() == 2);
  CHECK(st[0].kind == ScriptStep::Kind::straight);
  CHECK(st[0].time == 3.0);
  CHECK(st[1].kind == ScriptStep::Kind::s_motion);
  // It drives at the robot: its straight leg crosses the robot's straight drive.
  CHECK(overlaps(obstacle_drive(s.obstacles[0], st[0].speed * st[0].time), straight_drive(s)));
}

TEST_CASE("paper-two-dynamic-one-static: a static obstacle on the straight line to the goal", "[scenario][bundled]") {
  const Scenario s = bundled("paper-two-dynamic-one-static");
  int statics = 0, dynamics = 0;
  for (const auto& o : s.obstacles) {
    INFO(o.name);
    if (o.is_static) {
      ++statics;
      CHECK(overlaps(place(o.shape, o.start), straight_drive(s)));
      continue;
    }
    ++dynamics;
    REQUIRE(o.script.size() == 3);
    CHECK(o.script[0].kind == ScriptStep::Kind::wait);  // a small delay
    CHECK(o.script[0].time > 0.0);
    CHECK(o.script[0].time <= 3.0);
    CHECK(o.script[1].kind == ScriptStep::Kind::straight);
    CHECK(o.script[1].time == 2.0);
    CHECK(o.script[2].kind == ScriptStep::Kind::s_motion);
  }
  CHECK(statics == 1);
  CHECK(dynamics == 2);
}

TEST_CASE("crossing, head-on, corridor: obstacles cross or meet the straight drive", "[scenario][bundled]") {
  const Scenario c = bundled("crossing");
  REQUIRE(c.obstacles.size() == 1);
  const ObstacleSpec& x = c.obstacles[0];
  const Vec2 dir = (c.robot.goal - Vec2(c.robot.start.x, c.robot.start.y)).normalized();
  CHECK(std::abs(dir.dot(Vec2(std::cos(x.start.theta), std::sin(x.start.theta)))) < 1e-6);  // at right angles
  CHECK(overlaps(obstacle_drive(x, x.script[0].speed * x.script[0].time), straight_drive(c)));

  const Scenario h = bundled("head-on");
  REQUIRE(h.obstacles.size() == 1);
  const ObstacleSpec& o = h.obstacles[0];
  const Vec2 hdir = (h.robot.goal - Vec2(h.robot.start.x, h.robot.start.y)).normalized();
  CHECK(hdir.dot(Vec2(std::cos(o.start.theta), std::sin(o.start.theta))) < -0.999999);  // straight at the robot
  CHECK(overlaps(obstacle_drive(o, o.script[0].speed * o.script[0].time), straight_drive(h)));

  const Scenario k = bundled("corridor");
  CHECK(k.world.walls);
  CHECK(k.world.size == std::array<double, 2>{6.0, 1.2});
  REQUIRE(k.obstacles.size() == 1);
  CHECK(std::cos(k.obstacles[0].start.theta) < -0.999999);  // it comes the other way
  CHECK(overlaps(place(k.obstacles[0].shape, k.obstacles[0].start), straight_drive(k)));
}

TEST_CASE("stop-on-path, empty, blocked", "[scenario][bundled]") {
  const Scenario s = bundled("stop-on-path");
  REQUIRE(s.obstacles.size() == 1);
  const auto& st = s.obstacles[0].script;
  REQUIRE(st.size() == 2);
  REQUIRE(st[0].kind == ScriptStep::Kind::go_to);
  CHECK(st[1].kind == ScriptStep::Kind::stop);
  CHECK(std::isinf(st[1].time));
  const Vec2 end = st[0].points.back();
  CHECK(overlaps(place(s.obstacles[0].shape, Pose{end.x(), end.y(), 0.0}), straight_drive(s)));

  CHECK(bundled("empty").obstacles.empty());

  const Scenario b = bundled("blocked");
  REQUIRE(b.obstacles.size() == 1);
  const ObstacleSpec& wall = b.obstacles[0];
  CHECK(wall.is_static);
  CHECK(wall.shape.kind == Shape::Kind::box);
  CHECK(overlaps(place(wall.shape, wall.start), straight_drive(b)));
  // Room to go around: at least a robot's width plus 0.5 m between the wall and the world's edge, each side.
  const Bounds wb = bounds(place(wall.shape, wall.start));
  CHECK(wb.y0 >= 2 * b.robot.shape.radius + 0.5);
  CHECK(b.world.size[1] - wb.y1 >= 2 * b.robot.shape.radius + 0.5);
}

TEST_CASE("scenarios/README.md documents every planner key", "[scenario][readme]") {
  const std::string readme = read(kDir + "README.md");
  REQUIRE_FALSE(readme.empty());
  planner::PlannerParams p;
  planner::for_each_param(p, [&](const planner::ParamInfo& info, auto&) {
    INFO("planner key `" << info.key << "` is missing from scenarios/README.md; regenerate it: ramp_scenario_tests \"[.regen]\"");
    CHECK(readme.find(std::string("| `") + info.key + "` |") != std::string::npos);
  });
  const std::size_t b = readme.find(kBegin), e = readme.find(kEnd);
  REQUIRE(b != std::string::npos);
  REQUIRE(e != std::string::npos);
  INFO("the planner table of scenarios/README.md is stale; regenerate it: ramp_scenario_tests \"[.regen]\"");
  CHECK(readme.substr(b + std::string(kBegin).size(), e - b - std::string(kBegin).size()) == planner_params_markdown());
}

TEST_CASE("scenarios/README.md documents every key of the format", "[scenario][readme]") {
  const std::string readme = read(kDir + "README.md");
  std::vector<const format::Block*> blocks;
  all_blocks(format::root(), blocks);
  for (const format::Block* c : blocks)
    for (const auto& key : c->keys()) {
      INFO(key);
      // As a table key (`key`, `limits.key`, `motion_error.key`) or inside a step's or shape's form.
      const bool found = readme.find("`" + key + "`") != std::string::npos ||
                         readme.find("." + key + "`") != std::string::npos ||
                         readme.find("{" + key + ":") != std::string::npos ||
                         readme.find(" " + key + ": ") != std::string::npos;
      CHECK(found);
    }
}

TEST_CASE("the example of scenarios/README.md loads", "[scenario][readme]") {
  const std::string readme = read(kDir + "README.md");
  const std::size_t at = readme.find("## Example");
  REQUIRE(at != std::string::npos);
  const std::size_t b = readme.find("```yaml\n", at), e = readme.find("```\n", b + 8);
  REQUIRE(b != std::string::npos);
  REQUIRE(e != std::string::npos);
  const Scenario s = loads(readme.substr(b + 8, e - b - 8));
  CHECK(s.name == "example");
  CHECK(s.obstacles.size() == 3);
}

// Not run by default: `ramp_scenario_tests "[.regen]"` rewrites the generated tables of scenarios/README.md.
TEST_CASE("regenerate the planner table of scenarios/README.md", "[.regen]") {
  const std::string path = kDir + "README.md";
  std::vector<std::string> missing;
  const std::string readme = regenerate_readme(read(path), missing);
  INFO("blocks without markers: " << format::join(missing));
  REQUIRE(missing.empty());
  std::ofstream(path, std::ios::binary) << readme;
  CHECK(read(path).find(planner_params_markdown()) != std::string::npos);
}
