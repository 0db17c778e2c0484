// The OMPL baseline end to end: through `ramp batch` it reaches the goal of paper-one-dynamic in
// most seeds with commands within the limits and no NaN, and every run is deterministic per
// seed, twice in one process and across processes. In a build without OMPL, `--mode ompl` and
// `planner.mode: ompl` explain and exit 2, and the batch test is skipped with a warning.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../run_binary.hpp"
#include "planner/registry.hpp"
#include "sim/executive.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp::test;

namespace {

bool ompl_built() {
  const ramp::planner::PlannerEntry* e = ramp::planner::find_planner("ompl");
  return e && e->make;
}

std::vector<nlohmann::json> batch_rows(const TempDir& d, const std::string& name, const std::string& args) {
  const Result r = run_ramp("batch " + args + " --no-plots --quiet --out " + (d / name));
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::vector<nlohmann::json> rows;
  std::istringstream in(read_text(d / (name + "/runs.jsonl")));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(nlohmann::json::parse(line));
  return rows;
}

}  // namespace

TEST_CASE("without OMPL, --mode ompl and planner.mode: ompl explain and exit 2", "[app][ompl]") {
  if (ompl_built()) {
    // The same command lines are accepted: the mode exists in this build.
    TempDir d;
    const Result r = run_ramp("run scenarios/empty.yaml --mode ompl --quiet --out " + (d / "run"));
    INFO(r.err);
    CHECK(r.code == 0);
    return;
  }
  TempDir d;
  const Result r = run_ramp("run scenarios/paper-one-dynamic.yaml --mode ompl --out " + (d / "run"));
  CHECK(r.code == 2);
  CHECK(r.err.find("without OMPL") != std::string::npos);
  CHECK(r.err.find("libompl-dev") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d / "run"));
  const Result s = run_ramp("run scenarios/paper-one-dynamic.yaml --set planner.mode=ompl --out " + (d / "run"));
  CHECK(s.code == 2);
  CHECK(s.err.find("--set:1:") != std::string::npos);
  CHECK(s.err.find("libompl-dev") != std::string::npos);
  const Result b = run_ramp("batch scenarios/paper-one-dynamic.yaml --runs 2 --modes hybrid,ompl --out " + (d / "b"));
  CHECK(b.code == 2);
  CHECK(b.err.find("libompl-dev") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d / "b"));
}

TEST_CASE("ompl reaches the goal of paper-one-dynamic in most seeds, within the limits, deterministically",
          "[app][ompl][e2e]") {
  if (!ompl_built()) {
    WARN("this build has no OMPL (libompl-dev): the ompl end-to-end runs are skipped");
    return;
  }
  TempDir d;
  const std::string runs = "scenarios/paper-one-dynamic.yaml --seeds 1-12 --modes ompl";
  const auto rows = batch_rows(d, "threads", runs + " --isolation thread");
  REQUIRE(rows.size() == 12);
  int goals = 0;
  std::map<int, std::string> hash;
  for (const auto& row : rows) {
    INFO("seed " << row["seed"] << ": " << row["outcome"]);
    goals += row["outcome"] == "goal";
    hash[row["seed"].get<int>()] = row["trace_hash"].get<std::string>();
    CHECK(row["max_speed"].get<double>() <= 0.33 + 1e-3);
    CHECK(row["max_angular_speed"].get<double>() <= 0.785398 + 1e-3);
    CHECK(std::isfinite(row["path_length"].get<double>()));
    CHECK(std::isfinite(row["min_clearance"].get<double>()));
    CHECK(row["ompl_paths_taken"].get<double>() >= 1);
  }
  CHECK(goals >= 10);
  // The same seeds in processes of their own: the same runs.
  for (const auto& row : batch_rows(d, "processes", runs + " --isolation process"))
    CHECK(row["trace_hash"] == hash[row["seed"].get<int>()]);
}

TEST_CASE("an ompl run twice in one process and once in another gives one trace hash", "[app][ompl]") {
  if (!ompl_built()) {
    WARN("this build has no OMPL (libompl-dev): skipped");
    return;
  }
  auto loaded = ramp::sim::load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/paper-three-dynamic.yaml",
                                              {"planner.mode=ompl", "seed=5"});
  REQUIRE(loaded.scenario);
  const auto a = ramp::sim::run_scenario(*loaded.scenario);
  const auto b = ramp::sim::run_scenario(*loaded.scenario);
  CHECK(a.summary.trace_hash == b.summary.trace_hash);
  TempDir d;
  const Result r = run_ramp("run scenarios/paper-three-dynamic.yaml --mode ompl --seed 5 --quiet --out " + (d / "r"));
  REQUIRE((r.code == 0 || r.code == 3));
  const auto summary = nlohmann::json::parse(read_text(d / "r/summary.json"));
  CHECK(summary["trace_hash"] == a.summary.trace_hash);
  // Another seed, another run.
  auto other = ramp::sim::load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/paper-three-dynamic.yaml",
                                             {"planner.mode=ompl", "seed=6"});
  REQUIRE(other.scenario);
  CHECK(ramp::sim::run_scenario(*other.scenario).summary.trace_hash != a.summary.trace_hash);
}

TEST_CASE("ompl checks exact footprints when the scenario says so: a long wall's circle no longer blocks",
          "[app][ompl]") {
  if (!ompl_built()) {
    WARN("this build has no OMPL (libompl-dev): skipped");
    return;
  }
  // A 4 m x 0.4 m wall below the straight way: its circumcircle (2.02 m) covers the 3 m wide
  // world from edge to edge, the wall itself leaves 1 m above it.
  const std::string yaml =
      "name: wall\n"
      "duration: 40\n"
      "world: {size: [6, 3], walls: true}\n"
      "robot: {start: [0.5, 2.5, 0], goal: [5.5, 2.5]}\n"
      "planner: {mode: ompl}\n"
      "obstacles:\n"
      "  - {name: wall, shape: {box: [4, 0.4]}, start: [3, 1.2, 0], static: true}\n";
  auto circles = ramp::sim::load_scenario_text(yaml, "wall.yaml");
  REQUIRE(circles.scenario);
  CHECK(ramp::sim::run_scenario(*circles.scenario).summary.outcome != "goal");
  auto exact = ramp::sim::load_scenario_text(yaml, "wall.yaml", {"planner.exact_footprints=true"});
  REQUIRE(exact.scenario);
  CHECK(ramp::sim::run_scenario(*exact.scenario).summary.outcome == "goal");
}
