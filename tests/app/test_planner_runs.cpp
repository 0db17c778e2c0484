// The RAMP-H planner end to end through the binary: the paper's scenarios reached without
// collision in hybrid mode, the holonomic baseline slower, an obstacle that stops on the way
// passed, and every run deterministic per seed in both modes.

#include <catch2/catch.hpp>

#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../run_binary.hpp"

using namespace ramp::test;

namespace {
std::vector<nlohmann::json> read_jsonl(const std::string& path) {
  std::vector<nlohmann::json> rows;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(nlohmann::json::parse(line));
  return rows;
}
}  // namespace

TEST_CASE("hybrid reaches the goal of the paper's scenarios without collision and turns in place less than holonomic", "[planner][e2e]") {
  TempDir d;
  const Result r = run_ramp(
      "batch scenarios/paper-three-dynamic.yaml scenarios/paper-one-dynamic.yaml "
      "scenarios/paper-two-dynamic-one-static.yaml scenarios/stop-on-path.yaml --seeds 3-8 "
      "--modes hybrid,holonomic --no-plots --quiet --out " + (d / "b"));
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto rows = read_jsonl(d / "b/runs.jsonl");
  REQUIRE(rows.size() == 4 * 6 * 2);
  std::map<std::string, std::vector<double>> times, rotations, accel;  // "scenario/mode" -> per run
  for (const auto& row : rows) {
    const std::string key = row["scenario"].get<std::string>() + "/" + row["mode"].get<std::string>();
    INFO(key << " seed " << row["seed"] << ": " << row["outcome"]);
    if (row["mode"] == "hybrid") {
      CHECK(row["outcome"] == "goal");
      CHECK(row["collisions"] == 0);
      // no turning in place on the way, beyond the start and at most one stop
      CHECK(row["rotations_in_place"].get<int>() <= 3);
      CHECK(row["max_speed"].get<double>() <= 0.33 + 1e-3);
    }
    rotations[key].push_back(row["rotations_in_place"].get<double>());
    accel[key].push_back(row["mean_abs_accel"].get<double>());
    if (row["outcome"] == "goal") times[key].push_back(row["time_to_goal"].get<double>());
  }
  const auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
  };
  for (const char* sc : {"paper-three-dynamic", "paper-one-dynamic", "paper-two-dynamic-one-static"}) {
    const std::string h = std::string(sc) + "/hybrid", o = std::string(sc) + "/holonomic";
    INFO(sc);
    CHECK(mean(times[h]) > 14.5);  // at least the straight drive: 4.75 m at 0.33 m/s
    // the baseline stops and turns at every knot and switch; the hybrid planner drives through
    CHECK(mean(rotations[o]) > mean(rotations[h]) + 1.0);
    CHECK(mean(accel[o]) > mean(accel[h]));
  }
  // the obstacle that parks on the diagonal is passed (the robot does not wait for it forever)
  CHECK(times["stop-on-path/hybrid"].size() == 6);
}

TEST_CASE("inside walls the robot keeps off them: no run hits a wall", "[planner][e2e]") {
  TempDir d;
  const Result r = run_ramp("batch scenarios/corridor.yaml scenarios/warehouse-aisle.yaml --seeds 1-10 "
                            "--modes hybrid,holonomic --no-plots --quiet --out " + (d / "b"));
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto rows = read_jsonl(d / "b/runs.jsonl");
  REQUIRE(rows.size() == 2 * 10 * 2);
  int aisle_goals = 0;
  for (const auto& row : rows) {
    INFO(row["scenario"] << " " << row["mode"] << " seed " << row["seed"] << ": " << row["outcome"]);
    CHECK(row["first_collision_with"] != "wall");
    if (row["scenario"] == "warehouse-aisle" && row["mode"] == "hybrid" && row["outcome"] == "goal") ++aisle_goals;
  }
  CHECK(aisle_goals >= 7);  // 8 of 10 at the time of writing; before walls bounded the planner, 0
}

TEST_CASE("runs are deterministic per seed in both modes", "[planner][e2e]") {
  for (const char* mode : {"hybrid", "holonomic"}) {
    TempDir d;
    const std::string args = std::string("run --seed 4 --mode ") + mode + " --quiet --out ";
    const Result a = run_ramp(args + (d / "a"));
    const Result b = run_ramp(args + (d / "b"));
    REQUIRE((a.code == 0 || a.code == 3));
    const auto sa = nlohmann::json::parse(read_text(d / "a/summary.json"));
    const auto sb = nlohmann::json::parse(read_text(d / "b/summary.json"));
    INFO(mode);
    CHECK(sa["trace_hash"] == sb["trace_hash"]);
    CHECK(sa["control_cycles"] == sb["control_cycles"]);
    CHECK(sa["trajectory_switches"] == sb["trajectory_switches"]);
  }
}
