// The oracle end to end through the binary: the analytic minimum in an empty world; over many
// seeds of several scenarios, a trajectory the search found never touches anything in the Box2D
// world, and no other mode reaches the goal sooner on the same seed; deterministic runs; a
// robot that holds still when there is no way to the goal.
// RAMP_ORACLE_SEEDS=N runs seeds 1..N of the seeded scenarios (default 20).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../run_binary.hpp"

using namespace ramp::test;
using nlohmann::json;

namespace {

std::vector<json> read_jsonl(const std::string& path) {
  std::vector<json> rows;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(json::parse(line));
  return rows;
}

std::vector<json> batch(const TempDir& d, const std::string& args, std::size_t n) {
  const Result r = run_ramp("batch " + args + " --no-plots --quiet --out " + (d / "b"));
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto rows = read_jsonl(d / "b/runs.jsonl");
  REQUIRE(rows.size() == n);
  return rows;
}

int seeds_from_env() {
  const char* s = std::getenv("RAMP_ORACLE_SEEDS");
  return s && std::atoi(s) > 0 ? std::atoi(s) : 20;
}

constexpr double kStep = 0.01;  ///< the physics step of the bundled scenarios [s]

}  // namespace

TEST_CASE("oracle: in an empty world ramp run takes the analytic minimum time", "[oracle][e2e]") {
  TempDir d;
  const Result r = run_ramp("run scenarios/empty.yaml --mode oracle --quiet --out " + (d / "o"));
  REQUIRE(r.code == 0);
  const json s = json::parse(read_text(d / "o/summary.json"));
  // Accelerate at 1 m/s^2 to 0.33 m/s along the diagonal to the goal circle: 14.558 s.
  const double analytic = (std::hypot(3.5, 3.5) - 0.2) / 0.33 + 0.33 / 2;
  CHECK(s["outcome"] == "goal");
  CHECK(std::abs(s["time_to_goal"].get<double>() - analytic) <= kStep);
  CHECK(s["oracle_status"] == "found");
  CHECK(std::abs(s["oracle_planned_time"].get<double>() - s["time_to_goal"].get<double>()) <= kStep);
  CHECK(s["oracle_nodes_expanded"].get<double>() > 0);
  CHECK(s["oracle_nodes_generated"].get<double>() >= s["oracle_nodes_expanded"].get<double>());
  CHECK(s["motion_error"] == "off (oracle)");
  CHECK(s["start_ms"].get<double>() > 0.0);

  const Result h = run_ramp("run scenarios/empty.yaml --quiet --out " + (d / "h"));
  const json sh = json::parse(read_text(d / "h/summary.json"));
  CHECK_FALSE(sh.contains("oracle_status"));
  CHECK_FALSE(sh.contains("motion_error"));
}

TEST_CASE("oracle: a found trajectory never touches anything in the world and no mode is faster", "[oracle][e2e]") {
  // Within the discretisation: the oracle's time may exceed another mode's by one physics step
  // (the world reaches the goal a step after the plan at most); beyond that it is a failure.
  const int n = seeds_from_env();
  TempDir d;
  const std::string seeded =
      "scenarios/paper-three-dynamic.yaml scenarios/paper-one-dynamic.yaml scenarios/paper-two-dynamic-one-static.yaml "
      "scenarios/warehouse-aisle.yaml scenarios/bridge-lab.yaml";
  const std::string modes = " --modes oracle,hybrid,holonomic,direct";
  auto rows = batch(d, seeded + " --seeds 1-" + std::to_string(n) + modes, 5 * n * 4);
  // Scenarios whose obstacles do not depend on the seed: one seed each.
  TempDir d1;
  const auto fixed = batch(d1,
                           "scenarios/crossing.yaml scenarios/head-on.yaml scenarios/blocked.yaml "
                           "scenarios/stop-on-path.yaml scenarios/corridor.yaml --seeds 1-1" + modes,
                           5 * 4);
  rows.insert(rows.end(), fixed.begin(), fixed.end());

  std::map<std::string, std::map<std::string, json>> runs;  // "scenario seed" -> mode -> row
  for (const json& row : rows)
    runs[row["scenario"].get<std::string>() + " seed " + std::to_string(row["seed"].get<int>())]
        [row["mode"].get<std::string>()] = row;
  std::string touched, beaten;
  int found = 0;
  for (const auto& [run, by_mode] : runs) {
    const json& o = by_mode.at("oracle");
    REQUIRE(o.contains("oracle_status"));
    CHECK(o["max_speed"].get<double>() <= 0.33 + 1e-3);
    CHECK(o["max_angular_speed"].get<double>() <= 0.785398 + 1e-3);
    CHECK(std::isfinite(o["path_length"].get<double>()));
    if (o["oracle_status"] != "found") continue;
    ++found;
    if (o["outcome"] != "goal" || o["collisions"] != 0)
      touched += run + " (" + o["outcome"].get<std::string>() + ", " + o["first_collision_with"].get<std::string>() +
                 ")\n";
    if (o["outcome"] != "goal") continue;
    const double t = o["time_to_goal"].get<double>();
    for (const auto& [mode, row] : by_mode)
      if (mode != "oracle" && row["outcome"] == "goal" && row["time_to_goal"].get<double>() < t - kStep - 1e-9)
        beaten += run + ": " + mode + " " + std::to_string(row["time_to_goal"].get<double>()) + " s, oracle " +
                  std::to_string(t) + " s\n";
  }
  INFO("found a trajectory but touched something in the world:\n" << touched);
  CHECK(touched.empty());
  INFO("another mode reached the goal sooner:\n" << beaten);
  CHECK(beaten.empty());
  CHECK(found >= static_cast<int>(runs.size()) * 9 / 10);
}

TEST_CASE("oracle: runs are deterministic per seed", "[oracle][e2e]") {
  TempDir d;
  const std::string args = "run --seed 3 --mode oracle --quiet --out ";
  const Result a = run_ramp(args + (d / "a"));
  const Result b = run_ramp(args + (d / "b"));
  REQUIRE(a.code == 0);
  const json sa = json::parse(read_text(d / "a/summary.json"));
  const json sb = json::parse(read_text(d / "b/summary.json"));
  CHECK(sa["trace_hash"] == sb["trace_hash"]);
  CHECK(sa["oracle_nodes_expanded"] == sb["oracle_nodes_expanded"]);
  CHECK(sa["time_to_goal"] == sb["time_to_goal"]);
}

TEST_CASE("oracle: with no way to the goal the robot holds still and the run times out", "[oracle][e2e]") {
  TempDir d;
  {
    std::ofstream f(d / "walled.yaml");
    f << "name: walled\n"
         "duration: 10\n"
         "world: {size: [4, 4]}\n"
         "robot: {start: [0.5, 0.5, 0], goal: [3, 3]}\n"
         "obstacles:\n"
         "  - {name: n, shape: {box: [1.4, 0.1]}, start: [3.0, 3.6, 0], static: true}\n"
         "  - {name: s, shape: {box: [1.4, 0.1]}, start: [3.0, 2.4, 0], static: true}\n"
         "  - {name: w, shape: {box: [0.1, 1.1]}, start: [2.4, 3.0, 0], static: true}\n"
         "  - {name: e, shape: {box: [0.1, 1.1]}, start: [3.6, 3.0, 0], static: true}\n";
  }
  const Result r = run_ramp("run " + (d / "walled.yaml") + " --mode oracle --quiet --out " + (d / "o"));
  INFO(r.err);
  CHECK(r.code == 3);
  const json s = json::parse(read_text(d / "o/summary.json"));
  CHECK(s["oracle_status"] == "none");
  CHECK(s["outcome"] == "timeout");
  CHECK(s["path_length"].get<double>() == 0.0);
  CHECK(s["oracle_planned_time"].is_null());
}
