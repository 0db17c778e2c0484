// The `dwa` planner end to end through the binary: the paper's one-dynamic scenario and the
// blocked wall reached in most seeds, within the robot's limits, no NaN, deterministic.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../run_binary.hpp"

using namespace ramp::test;

namespace {
std::vector<nlohmann::json> rows_of(const std::string& path) {
  std::vector<nlohmann::json> rows;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(nlohmann::json::parse(line));
  return rows;
}
}  // namespace

TEST_CASE("dwa reaches the goal in most seeds, within the limits, with no NaN", "[dwa][e2e]") {
  TempDir d;
  const Result r = run_ramp(
      "batch scenarios/paper-one-dynamic.yaml scenarios/paper-two-dynamic-one-static.yaml scenarios/blocked.yaml "
      "--seeds 1-20 --modes dwa --no-plots --quiet --out " +
      (d / "b"));
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto rows = rows_of(d / "b/runs.jsonl");
  REQUIRE(rows.size() == 60);
  std::map<std::string, int> goals;
  for (const auto& row : rows) {
    INFO(row["scenario"] << " seed " << row["seed"] << ": " << row["outcome"]);
    CHECK(row["mode"] == "dwa");
    CHECK(row["outcome"] != "fault");
    // NaN or infinity would be written as null
    for (const char* k : {"path_length", "min_clearance", "max_speed", "max_angular_speed", "sim_time"})
      CHECK(row[k].is_number());
    CHECK(row["max_speed"].get<double>() <= 0.33 + 1e-3);
    CHECK(row["max_angular_speed"].get<double>() <= 0.785398 + 1e-3);
    CHECK(row["max_lateral_speed"].get<double>() < 1e-3);  // no sideways motion
    // each choice is a control cycle; DWA has no trajectory to switch
    CHECK(row["control_cycles"] == row["planning_cycles"]);
    CHECK(row["trajectory_switches"] == 0);
    if (row["outcome"] != "goal") continue;
    ++goals[row["scenario"].get<std::string>()];
    // away from contacts the accelerations are the window's
    CHECK(row["max_accel"].get<double>() <= 1.0 + 0.01);
    CHECK(row["max_angular_accel"].get<double>() <= 1.570796 + 0.01);
    CHECK(row["time_to_goal"].get<double>() > 14.3);  // at least the straight drive
  }
  // all 20 of each at the time of writing
  CHECK(goals["paper-one-dynamic"] >= 18);
  CHECK(goals["paper-two-dynamic-one-static"] >= 16);
  CHECK(goals["blocked"] >= 18);  // around the wall: the navigation function's path
}

TEST_CASE("dwa runs are deterministic per seed", "[dwa][e2e]") {
  TempDir d;
  const std::string args = "run scenarios/paper-three-dynamic.yaml --seed 4 --mode dwa --quiet --out ";
  const Result a = run_ramp(args + (d / "a"));
  const Result b = run_ramp(args + (d / "b"));
  INFO(a.err);
  REQUIRE((a.code == 0 || a.code == 3));
  const auto sa = nlohmann::json::parse(read_text(d / "a/summary.json"));
  const auto sb = nlohmann::json::parse(read_text(d / "b/summary.json"));
  CHECK(sa["mode"] == "dwa");
  CHECK(sa["trace_hash"] == sb["trace_hash"]);
  CHECK(sa["planning_cycles"] == sb["planning_cycles"]);
  CHECK(sa["dwa_fallback_cycles"] == sb["dwa_fallback_cycles"]);
}

TEST_CASE("dwa's block: planner.dwa keys change the run, bad ones are refused where they are", "[dwa][e2e]") {
  TempDir d;
  const std::string run = "run scenarios/paper-one-dynamic.yaml --seed 2 --mode dwa --quiet --out ";
  const Result a = run_ramp(run + (d / "a"));
  const Result b = run_ramp(run + (d / "b") + " --set planner.dwa.velocity_weight=1");
  INFO(a.err << b.err);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  const auto sa = nlohmann::json::parse(read_text(d / "a/summary.json"));
  const auto sb = nlohmann::json::parse(read_text(d / "b/summary.json"));
  CHECK(sa["trace_hash"] != sb["trace_hash"]);
  CHECK(sb["time_to_goal"].get<double>() < sa["time_to_goal"].get<double>());  // faster with more weight on speed

  const Result range = run_ramp(run + (d / "c") + " --set planner.dwa.horizon=0");
  CHECK(range.code == 2);
  CHECK(range.err.find("planner.dwa.horizon") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d / "c"));

  // another planner's key in the dwa block, at its line and column
  {
    std::ofstream f(d / "t.yaml");
    f << "name: t\nworld: {size: [3.5, 3.5]}\nrobot: {start: [0, 0, 0], goal: [3, 3]}\n"
         "planner: {mode: dwa, dwa: {max_expansions: 10}}\n";
  }
  const Result other = run_ramp("run " + (d / "t.yaml") + " --quiet --out " + (d / "e"));
  INFO(other.err);
  CHECK(other.code == 2);
  CHECK(other.err.find("t.yaml:4:28:") != std::string::npos);
  CHECK(other.err.find("max_expansions") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d / "e"));
}
