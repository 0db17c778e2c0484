// The JSON Schema of the format: current with the tables, accepting every bundled scenario,
// refusing malformed ones the loader refuses too (validated with python3-jsonschema).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "sim/scenario/generators/registry.hpp"
#include "sim/scenario/json_schema.hpp"
#include "sim/scenario/scenario_writer.hpp"
#include "test_scenario_helpers.hpp"
#include "yaml_json.hpp"

using namespace ramp::sim;
using namespace ramp::sim::test;
namespace fs = std::filesystem;

namespace {

const std::string kDir = std::string(RAMP_SOURCE_DIR) + "/scenarios/";
const std::string kSchema = kDir + "scenario.schema.json";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Validates JSON files against a draft-07 schema; prints "ok" or the first error, one line each.
/// (No single quote in it: it is passed to `python3 -c` in single quotes.)
const char* const kValidate =
    "import json, sys\n"
    "try:\n"
    "    import jsonschema\n"
    "except ImportError:\n"
    "    sys.exit(\"python3-jsonschema is missing: run scripts/setup.sh\")\n"
    "schema = json.load(open(sys.argv[1]))\n"
    "jsonschema.Draft7Validator.check_schema(schema)\n"
    "v = jsonschema.Draft7Validator(schema)\n"
    "for f in sys.argv[2:]:\n"
    "    errors = sorted(v.iter_errors(json.load(open(f))), key=lambda e: list(e.path))\n"
    "    print(\"ok\" if not errors else \"refused: \" + errors[0].message.replace(chr(10), \" \"))\n";

/// The schema's verdict on each YAML text: "ok" or "refused: why".
std::vector<std::string> schema_verdicts(const std::vector<std::string>& texts) {
  const fs::path dir = fs::temp_directory_path() / ("ramp_schema_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const char* env = std::getenv("RAMP_PYTHON");
  // The script has no single quote: it goes to python3 -c as one shell word.
  std::string cmd = std::string(env && *env ? env : "/usr/bin/python3") + " -c '" + kValidate + "' " + kSchema;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const fs::path p = dir / (std::to_string(i) + ".json");
    std::ofstream(p) << yaml_to_json(texts[i]);
    cmd += " " + p.string();
  }
  std::vector<std::string> lines;
  if (FILE* out = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (std::fgets(buf, sizeof buf, out)) {
      std::string l(buf);
      if (!l.empty() && l.back() == '\n') l.pop_back();
      lines.push_back(l);
    }
    ::pclose(out);
  }
  fs::remove_all(dir);
  return lines;
}

}  // namespace

TEST_CASE("scenarios/scenario.schema.json is the JSON Schema of the format's tables", "[scenario][schema]") {
  INFO("scenarios/scenario.schema.json is stale; regenerate it: build/ramp schema > scenarios/scenario.schema.json");
  CHECK(read(kSchema) == scenario_json_schema());
}

TEST_CASE("every bundled scenario and the README's example are valid by the JSON Schema", "[scenario][schema]") {
  std::vector<std::string> names, texts;
  for (const auto& e : fs::directory_iterator(kDir))
    if (e.path().extension() == ".yaml") {
      names.push_back(e.path().filename().string());
      texts.push_back(read(e.path().string()));
    }
  const std::string readme = read(kDir + "README.md");
  const std::size_t at = readme.find("```yaml\n", readme.find("## Example"));
  REQUIRE(at != std::string::npos);
  names.push_back("README.md example");
  texts.push_back(readme.substr(at + 8, readme.find("```\n", at + 8) - at - 8));
  REQUIRE(names.size() >= 12);
  const std::vector<std::string> verdicts = schema_verdicts(texts);
  REQUIRE(verdicts.size() == texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    INFO(names[i] << ": " << verdicts[i]);
    CHECK(loads(texts[i]).name.size() > 0);
    CHECK(verdicts[i] == "ok");
  }
}

TEST_CASE("generated scenes are valid by the JSON Schema", "[scenario][schema][generators]") {
  std::vector<std::string> names, texts;
  for (const auto& f : gen::families())
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const gen::Generated g = f.generate(seed, {}, "--set");
      REQUIRE(g.scene.has_value());
      names.push_back(std::string(f.name) + " seed " + std::to_string(seed));
      texts.push_back(scenario_yaml(*g.scene));
    }
  const std::vector<std::string> verdicts = schema_verdicts(texts);
  REQUIRE(verdicts.size() == texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    INFO(names[i] << ": " << verdicts[i]);
    CHECK(verdicts[i] == "ok");
  }
}

TEST_CASE("the JSON Schema refuses malformed scenarios that the loader refuses", "[scenario][schema]") {
  const std::string head = "name: t\nworld: {size: [4, 4]}\n";
  const std::string robot = "robot: {start: [1, 1, 0], goal: [3, 3]}\n";
  const std::string base = head + robot;
  const std::vector<std::string> bad{
      base + "colour: red\n",                                                          // unknown key
      head + "robot: {start: [1, 1, 0], goal: [3, 3], goal_tolerence: 0.2}\n",          // misspelt key
      base + "duration: \"60\"\n",                                                     // text for a number
      base + "duration: [1]\n",                                                        // a list for a number
      head + "robot: {start: [1, 1, 0], goal: [3, 3], limits: {v: -0.3}}\n",           // negative limit
      head + "robot: {start: [1, 1, 0], goal: [3, 3], limits: {w: 0}}\n",              // zero limit
      "name: t\nworld: {size: [0, 4]}\n" + robot,                                      // zero size
      "name: t\nworld: {size: [4, 4], walls: yes}\n" + robot,                          // yes is not a bool
      "name: t\nworld: {size: [4, 4], margin: -1}\n" + robot,                          // negative margin
      head + "robot: {start: [1, 1], goal: [3, 3]}\n",                                 // a pose of two numbers
      head + "robot: {start: [1, 1, 0], goal: [3, 3, 0, 1]}\n",                        // a goal of four
      head + "robot: {goal: [3, 3]}\n",                                                // no start
      "world: {size: [4, 4]}\n" + robot,                                               // no name
      "name: Paper\nworld: {size: [4, 4]}\n" + robot,                                  // name pattern
      head + "robot: {shape: {hexagon: 1}, start: [1, 1, 0], goal: [3, 3]}\n",        // unknown shape
      head + "robot: {shape: {circle: 0.2, box: [1, 1]}, start: [1, 1, 0], goal: [3, 3]}\n",  // two shapes
      head + "robot: {shape: {}, start: [1, 1, 0], goal: [3, 3]}\n",                   // no shape
      head + "robot: {shape: {octagon: 0.005}, start: [1, 1, 0], goal: [3, 3]}\n",     // too small
      head + "robot: {shape: {box: [0.4]}, start: [1, 1, 0], goal: [3, 3]}\n",         // a box of one side
      head + "robot: {shape: {polygon: [[0, 0], [1, 0]]}, start: [1, 1, 0], goal: [3, 3]}\n",  // two vertices
      base + "planner: {mode: fast}\n",                                                // unknown mode
      base + "planner: {population: 0}\n",                                             // out of range
      base + "planner: {populaton: 3}\n",                                              // misspelt
      base + "sim: {physics_hz: 0}\n",                                                 // out of range
      base + "seed: -1\n",                                                             // negative seed
      base + "obstacles: {a: 1}\n",                                                    // a map for a list
      base + "obstacles: [{start: [3, 3, 0]}]\n",                                      // obstacle without name
      base + "obstacles: [{name: robot, start: [3, 3, 0]}]\n",                         // reserved name
      base + "obstacles: [{name: o, start: [3, 3, 0], speed: 1}]\n",                   // unknown obstacle key
      base + "obstacles: [{name: o, start: [3, 3, 0], script: [{wait: 1, stop: 2}]}]\n",     // two step kinds
      base + "obstacles: [{name: o, start: [3, 3, 0], script: [{jump: 1}]}]\n",        // unknown step
      base + "obstacles: [{name: o, start: [3, 3, 0], script: [{wait: 0}]}]\n",        // zero wait
      base + "obstacles: [{name: o, start: [3, 3, 0], script: [{stop: never}]}]\n",    // stop: never
      base + "obstacles: [{name: o, start: [3, 3, 0], script: [{straight: {speed: 1}}]}]\n",  // no time
      base + "obstacles: [{name: o, start: [3, 3, 0], script: [{goto: {points: [], speed: 1}}]}]\n",  // no points
      base + "bridge: {cmd_vel: 'cmd vel'}\n",                                         // topic pattern
      base + "bridge: {node: my/node}\n",                                              // node pattern
      base + "bridge: {odom_origin: zero}\n",                                          // unknown origin
      base + "bridge: {command_hz: 0}\n",                                              // out of range
  };
  const std::vector<std::string> verdicts = schema_verdicts(bad);
  REQUIRE(verdicts.size() == bad.size());
  for (std::size_t i = 0; i < bad.size(); ++i) {
    INFO(bad[i] << "schema: " << verdicts[i]);
    CHECK_FALSE(load(bad[i]).errors.empty());
    CHECK(verdicts[i].rfind("refused: ", 0) == 0);
  }
}
