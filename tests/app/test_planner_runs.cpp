// The RAMP-H planner end to end through the binary: the paper's scenarios reached without
// collision in hybrid mode, the holonomic baseline slower, an obstacle that stops on the way
// passed, walls kept off, and every run deterministic per seed in both modes.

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

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

/// The rows of `ramp batch ARGS --no-plots --quiet`, which must succeed with `n` rows.
std::vector<nlohmann::json> batch(const TempDir& d, const std::string& args, std::size_t n) {
  const Result r = run_ramp("batch " + args + " --no-plots --quiet --out " + (d / "b"));
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto rows = read_jsonl(d / "b/runs.jsonl");
  REQUIRE(rows.size() == n);
  return rows;
}

/// The search `tuned` had (population 32, 40 children a cycle), its predictions (through the
/// world's edges) and its control cycles (the executing trajectory not kept where its own path
/// had no transition; no turn in place when stuck; no cap on the turn rate's jumps at joints)
/// when the seeds of the regression tests below were found: a larger search, predictions kept
/// inside the edges, keep_executing or joint_dw run those seeds differently (most no longer meet the case a test is about), so they pin them.
const char* const kSearchOfTheSeeds =
    " --set planner.population=32 --set planner.children_per_cycle=40 --set planner.prediction_edges=false"
    " --set planner.keep_executing=false --set planner.turn_when_stuck=false --set planner.joint_dw=0";

/// The row of tuned hybrid's run of paper-three-dynamic on `seed`, at the search the seeds were
/// found with, and with `sets` added.
nlohmann::json tuned_three_dynamic(int seed, const std::string& sets = "") {
  TempDir d;
  const std::string s = std::to_string(seed);
  return batch(d,
               "scenarios/paper-three-dynamic.yaml --seeds " + s + "-" + s + " --modes hybrid --set planner.profile=tuned" +
                   kSearchOfTheSeeds + sets,
               1)[0];
}

const char* const kPaperScenarios =
    "scenarios/paper-three-dynamic.yaml scenarios/paper-one-dynamic.yaml scenarios/paper-two-dynamic-one-static.yaml ";

}  // namespace

TEST_CASE("hybrid reaches the goal of the paper's scenarios without collision and passes an obstacle that stops",
          "[planner][e2e]") {
  TempDir d;
  const auto rows = batch(d, std::string(kPaperScenarios) + "scenarios/stop-on-path.yaml --seeds 3-8 --modes hybrid --set planner.profile=tuned",
                          4 * 6);
  for (const auto& row : rows) {
    INFO(row["scenario"] << " seed " << row["seed"] << ": " << row["outcome"]);
    CHECK(row["outcome"] == "goal");
    CHECK(row["collisions"] == 0);
    CHECK(row["time_to_goal"].get<double>() > 14.5);  // at least the straight drive: 4.75 m at 0.33 m/s
    // no turning in place on the way, beyond the start
    CHECK(row["rotations_in_place"].get<int>() <= 1);
    CHECK(row["rotations_after_start"] == 0);
    CHECK(row["max_speed"].get<double>() <= 0.33 + 1e-3);
  }
}

TEST_CASE("tuned hybrid curves where it used to stop and turn: no rotation in place after the start",
          "[planner][e2e]") {
  // Seeds 1-40 of paper-three-dynamic: before arc_turns, seeds 11 (three times), 38 and 40 turned
  // in place on the way (a switch no transition fits, a knot no corner fits).
  // Seed 40 was one of tuned's avoidable collisions at a population of 32 (hit by ob2 at 17.9 s,
  // every option predicted to collide; results/README.md); at 48 all 40 reach the goal.
  TempDir d;
  const auto rows = batch(d, "scenarios/paper-three-dynamic.yaml --seeds 1-40 --modes hybrid --set planner.profile=tuned", 40);
  int goals = 0;
  for (const auto& row : rows) {
    INFO("seed " << row["seed"] << ": " << row["outcome"]);
    CHECK((row["outcome"] == "goal" || row["outcome"] == "collision"));
    goals += row["outcome"] == "goal";
    CHECK(row["rotations_after_start"] == 0);
  }
  CHECK(goals >= 39);
}

TEST_CASE("tuned hybrid leaves a pause on a curve: no rotation in place after the start", "[planner][e2e]") {
  // Seeds of paper-three-dynamic on which tuned hybrid, resuming after a pause, used to turn in
  // place onto its way out: 143-498 before a paused robot waited replan_after for an arc out
  // instead (09f761c), 1762 and 2063 (paused more than 2 s) before it then backed along an arc.
  for (const int seed : {143, 188, 354, 498, 1762, 2063}) {
    const nlohmann::json row = tuned_three_dynamic(seed);
    INFO("seed " << seed << ": " << row["outcome"]);
    CHECK(row["outcome"] == "goal");
    CHECK(row["time_split"]["paused"].get<double>() > 0.0);
    CHECK(row["rotations_after_start"] == 0);
  }
}

TEST_CASE("tuned hybrid passes through rest without turning in place", "[planner][e2e]") {
  // Seeds of paper-three-dynamic on which tuned hybrid, before track_keep_radius, turned briefly
  // in place (0.001-0.003 rad at 0.11-0.15 rad/s) while passing through rest: at a knot it
  // stopped at (126, 619), or coming out of backing off (812; 279 until escapes kept clear of
  // the obstacles) or of a pause (236).
  for (const int seed : {126, 236, 619, 812}) {
    const nlohmann::json row = tuned_three_dynamic(seed);
    INFO("seed " << seed << ": " << row["outcome"]);
    CHECK(row["outcome"] == "goal");
    CHECK(row["rotations_after_start"] == 0);
    // and with the tracking as it was, the turn in place is back (the test can fail)
    CHECK(tuned_three_dynamic(seed, " --set planner.track_keep_radius=false")["rotations_after_start"].get<int>() >= 1);
  }
}

TEST_CASE("holonomic takes longer on average, turns in place more and drives less smoothly", "[planner][e2e]") {
  // Over seeds 1-20 of each paper scenario, runs that reached the goal. The gap in time is
  // small in paper-three-dynamic (0.8 s at the time of writing, within the spread of the runs;
  // the paper's is 12.6 s) and 4.6 s in paper-two-dynamic-one-static.
  TempDir d;
  const auto rows = batch(d, std::string(kPaperScenarios) + "--seeds 1-20 --modes hybrid,holonomic", 3 * 20 * 2);
  std::map<std::string, std::vector<double>> times, rotations, accel;  // "scenario/mode" -> per run
  for (const auto& row : rows) {
    if (row["outcome"] != "goal") continue;
    const std::string key = row["scenario"].get<std::string>() + "/" + row["mode"].get<std::string>();
    times[key].push_back(row["time_to_goal"].get<double>());
    rotations[key].push_back(row["rotations_in_place"].get<double>());
    accel[key].push_back(row["mean_abs_accel"].get<double>());
  }
  for (const char* sc : {"paper-three-dynamic", "paper-one-dynamic", "paper-two-dynamic-one-static"}) {
    const std::string h = std::string(sc) + "/hybrid", o = std::string(sc) + "/holonomic";
    INFO(sc << ": hybrid " << mean(times[h]) << " s over " << times[h].size() << ", holonomic " << mean(times[o])
            << " s over " << times[o].size());
    REQUIRE(times[h].size() >= 10);
    REQUIRE(times[o].size() >= 10);
    CHECK(mean(times[o]) > mean(times[h]));
    // the baseline stops and turns at knots and switches; the hybrid planner drives through
    CHECK(mean(rotations[o]) > mean(rotations[h]) + 1.0);
    CHECK(mean(accel[o]) > mean(accel[h]));
  }
}

TEST_CASE("inside walls the robot keeps off them: no run hits a wall", "[planner][e2e]") {
  TempDir d;
  const auto rows =
      batch(d, "scenarios/corridor.yaml scenarios/warehouse-aisle.yaml --seeds 1-10 --modes hybrid,holonomic", 2 * 10 * 2);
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

TEST_CASE("a trajectory that ends outside the goal region is replanned, not waited on", "[planner][e2e]") {
  // Adjust's offsets move a trajectory's end with the rest of it. On these seeds (profile tuned)
  // the last trajectory ended 0.20-0.28 m from the goal, just outside its 0.2 m tolerance, and
  // the robot stood there until the run's timeout: nothing was left to switch to. Without
  // skip_tight_knots, added to the profile later, and at the search of the time, so that the
  // runs stay those of the failure.
  TempDir d;
  const auto rows = batch(d,
                          "scenarios/paper-three-dynamic.yaml --seeds 1885-1887 --modes hybrid --set planner.profile=tuned "
                          "--set planner.skip_tight_knots=false" +
                              std::string(kSearchOfTheSeeds),
                          3);
  for (const auto& row : rows) {
    INFO("seed " << row["seed"] << ": " << row["outcome"] << ", " << row["goal_error"] << " m from the goal");
    CHECK(row["outcome"] == "goal");
    CHECK(row["time_to_goal"].get<double>() < 30.0);
  }
}

namespace {
/// The row of tuned hybrid's run of paper-three-dynamic on `seed`, with `sets`: the profile as it
/// was when keep_executing and turn_when_stuck were added for these seeds (joint_dw, added later,
/// runs them otherwise: both then reach the goal without either key).
nlohmann::json tuned_now(int seed, const std::string& sets = "") {
  TempDir d;
  const std::string s = std::to_string(seed);
  return batch(d,
               "scenarios/paper-three-dynamic.yaml --seeds " + s + "-" + s +
                   " --modes hybrid --set planner.profile=tuned --set planner.joint_dw=0" + sets,
               1)[0];
}
}  // namespace

TEST_CASE("the executing trajectory stays a candidate: a robot driving away from the goal turns back", "[planner][e2e]") {
  // On seed 258 the robot, past the goal and heading west along the top of the region, had no
  // transition from its own plan onto its own path (the goal behind it): that member could not be
  // switched onto, any other won each control cycle, and each turned later than the last. The
  // robot drove west for 14 s and reached the goal in 40 s.
  const auto without = tuned_now(258, " --set planner.keep_executing=false");
  const auto with = tuned_now(258);
  INFO("without: " << without["outcome"] << " " << without["time_to_goal"] << "; with: " << with["outcome"] << " "
                   << with["time_to_goal"]);
  REQUIRE(without["outcome"] == "goal");
  REQUIRE(with["outcome"] == "goal");
  CHECK(without["time_to_goal"].get<double>() > 35.0);
  CHECK(with["time_to_goal"].get<double>() < 25.0);
  CHECK(with["path_length"].get<double>() < without["path_length"].get<double>() - 3.0);
}

TEST_CASE("a robot paused in a corner where no arc backs it out turns in place and goes on", "[planner][e2e]") {
  // On seed 225 the robot stands paused in the region's corner from 25 s on, facing it: every
  // path that backs along an arc first stays predicted to collide, so it waited out the run.
  const auto without = tuned_now(225, " --set planner.turn_when_stuck=false");
  const auto with = tuned_now(225);
  INFO("without: " << without["outcome"] << ", paused " << without["time_split"]["paused"] << " s; with: "
                   << with["outcome"]);
  CHECK(without["outcome"] == "timeout");
  CHECK(without["time_split"]["paused"].get<double>() > 30.0);
  CHECK(with["outcome"] == "goal");
  CHECK(with["collisions"].get<int>() == 0);
}
