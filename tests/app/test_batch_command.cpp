// `ramp batch` through the binary: row count, independence from --jobs and isolation,
// shards merged equal the whole, tables against an independent computation, failures
// recorded, bad usage.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../run_binary.hpp"
#include "planner/registry.hpp"

using namespace ramp::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Two short scenarios: an empty world the robot crosses in ~15 s, and the paper's case cut to
// 20 s. 2 scenarios x 2 modes x 4 seeds = 16 runs of at most 20 s of sim time each.
const std::string kScenarios = "scenarios/empty.yaml scenarios/paper-three-dynamic.yaml";
const std::string kShort = " --set duration=20 --seeds 1-4 --no-plots --quiet";

/// runs.csv as a header and rows of cells (the test's data holds no quoted cells).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    REQUIRE(it != header.end());
    return static_cast<std::size_t>(it - header.begin());
  }
  const std::string& at(std::size_t row, const std::string& name) const { return rows[row][col(name)]; }
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.emplace_back();
  return cells;
}

Csv read_csv(const std::string& path) {
  const std::string text = read_text(path);
  REQUIRE(text.find('"') == std::string::npos);
  Csv csv;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  csv.header = split(line, ',');
  while (std::getline(in, line)) {
    csv.rows.push_back(split(line, ','));
    REQUIRE(csv.rows.back().size() == csv.header.size());
  }
  return csv;
}

/// runs.csv without its wall-clock columns: what must not depend on --jobs, isolation or shards.
std::string deterministic_view(const std::string& path) {
  const Csv csv = read_csv(path);
  const auto wall = [](const std::string& c) {
    return c == "wall_time" || c == "realtime_factor" || c == "start_ms" ||
           (c.rfind("planning_cycle_ms.", 0) == 0 && c != "planning_cycle_ms.n");
  };
  std::string view;
  for (const auto& row : csv.rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      if (!wall(csv.header[i])) view += row[i] + ",";
    view += "\n";
  }
  return view;
}

json read_json(const std::string& path) { return json::parse(read_text(path)); }

/// Set an environment variable for the children of this test, unset at scope exit.
struct ScopedEnv {
  std::string name;
  ScopedEnv(const std::string& n, const std::string& value) : name(n) { ::setenv(n.c_str(), value.c_str(), 1); }
  ~ScopedEnv() { ::unsetenv(name.c_str()); }
};

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

/// t_{0.975, df} for df = 1..10, from published tables.
double t975(std::size_t df) {
  static const double t[] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281};
  REQUIRE(df >= 1);
  REQUIRE(df <= 10);
  return t[df - 1];
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

TEST_CASE("a batch runs every scenario x mode x seed, in order, as `ramp run` would", "[batch]") {
  TempDir d;
  const Result r = run_ramp("batch " + kScenarios + kShort + " --jobs 2 --out " + (d / "b"));
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());  // --quiet
  for (const char* f : {"runs.csv", "runs.jsonl", "paths.jsonl", "summary.json", "tables.md"})
    CHECK(fs::exists(fs::path(d / "b") / f));
  const Csv csv = read_csv(d / "b/runs.csv");
  REQUIRE(csv.rows.size() == 2u * 2u * 4u);
  CHECK(csv.header.front() == "scenario");
  // the fixed header ends with `failure`; RAMP-H's own figure (children_made) follows it
  CHECK(csv.header.back() == "children_made");
  CHECK(csv.header[csv.header.size() - 2] == "failure");
  // sorted by scenario (as given), mode (as given), seed
  std::size_t i = 0;
  for (const char* scenario : {"empty", "paper-three-dynamic"})
    for (const char* mode : {"hybrid", "holonomic"})
      for (int seed = 1; seed <= 4; ++seed, ++i) {
        CHECK(csv.at(i, "scenario") == scenario);
        CHECK(csv.at(i, "mode") == mode);
        CHECK(csv.at(i, "seed") == std::to_string(seed));
        const std::string outcome = csv.at(i, "outcome");
        CHECK((outcome == "goal" || outcome == "collision" || outcome == "timeout"));
        CHECK(csv.at(i, "failure").empty());
      }
  // one row against `ramp run` with the same seed, mode and overrides
  const Result one = run_ramp("run scenarios/paper-three-dynamic.yaml --seed 3 --mode holonomic --set duration=20 --quiet --out " +
                              (d / "one"));
  REQUIRE((one.code == 0 || one.code == 3));
  const json s = read_json(d / "one/summary.json");
  CHECK(csv.at(2 * 4 + 4 + 2, "trace_hash") == s["trace_hash"].get<std::string>());
  CHECK(num(csv.at(2 * 4 + 4 + 2, "path_length")) == Approx(s["path_length"].get<double>()).epsilon(1e-12));
  // paths: one per run, starting at the robot's start
  std::istringstream paths(read_text(d / "b/paths.jsonl"));
  std::string line;
  int n = 0;
  while (std::getline(paths, line)) {
    const json p = json::parse(line);
    REQUIRE(!p["x"].empty());
    CHECK(p["x"][0].get<double>() == Approx(0.0).margin(1e-3));
    CHECK(p["y"][0].get<double>() == Approx(0.0).margin(1e-3));
    ++n;
  }
  CHECK(n == 16);
}

TEST_CASE("results do not depend on --jobs or on the isolation", "[batch]") {
  TempDir d;
  const Result a = run_ramp("batch " + kScenarios + kShort + " --jobs 1 --out " + (d / "j1"));
  const Result b = run_ramp("batch " + kScenarios + kShort + " --jobs 2 --out " + (d / "j2"));
  const Result c = run_ramp("batch " + kScenarios + kShort + " --jobs 2 --isolation thread --out " + (d / "t2"));
  INFO(a.err << b.err << c.err);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  REQUIRE(c.code == 0);
  const std::string view = deterministic_view(d / "j1/runs.csv");
  CHECK(view == deterministic_view(d / "j2/runs.csv"));
  CHECK(view == deterministic_view(d / "t2/runs.csv"));
  CHECK(read_json(d / "j1/summary.json")["batch"]["id"] == read_json(d / "j2/summary.json")["batch"]["id"]);
}

TEST_CASE("shards merged equal the whole batch, merging refuses other batches and overlaps", "[batch]") {
  TempDir d;
  REQUIRE(run_ramp("batch " + kScenarios + kShort + " --out " + (d / "whole")).code == 0);
  for (int i = 1; i <= 3; ++i) {
    const Result r = run_ramp("batch " + kScenarios + kShort + " --shard " + std::to_string(i) + "/3 --out " +
                              (d / ("s" + std::to_string(i))));
    INFO(r.err);
    REQUIRE(r.code == 0);
  }
  // 16 runs in three parts: 5, 5, 6
  CHECK(read_csv(d / "s1/runs.csv").rows.size() == 5);
  CHECK(read_csv(d / "s3/runs.csv").rows.size() == 6);
  const json shard = read_json(d / "s1/summary.json");
  CHECK(shard["batch"]["complete"] == false);
  CHECK(shard["batch"]["runs_in_batch"] == 16);

  // (one test case without sections, so the shards run once)
  {
    INFO("merged, in any order, they equal the whole");
    const Result m = run_ramp("batch --merge " + (d / "s3") + " " + (d / "s1") + " " + (d / "s2") + " --no-plots --out " +
                              (d / "merged"));
    INFO(m.err);
    REQUIRE(m.code == 0);
    CHECK(deterministic_view(d / "merged/runs.csv") == deterministic_view(d / "whole/runs.csv"));
    // and hold the shards' rows unchanged, wall-clock columns included
    std::string rows;
    for (const char* s : {"s1", "s2", "s3"}) {
      const std::string text = read_text(fs::path(d / s) / "runs.csv");
      rows += text.substr(text.find('\n') + 1);
    }
    const std::string merged_csv = read_text(d / "merged/runs.csv");
    CHECK(merged_csv.substr(merged_csv.find('\n') + 1) == rows);
    const json merged = read_json(d / "merged/summary.json");
    CHECK(merged["batch"]["complete"] == true);
    CHECK(merged["batch"]["id"] == read_json(d / "whole/summary.json")["batch"]["id"]);
    // the outcome counts of every scenario and mode are those of the whole
    const json whole = read_json(d / "whole/summary.json");
    for (std::size_t s = 0; s < 2; ++s)
      for (std::size_t m2 = 0; m2 < 2; ++m2)
        CHECK(merged["scenarios"][s]["modes"][m2]["outcomes"] == whole["scenarios"][s]["modes"][m2]["outcomes"]);
  }
  {
    INFO("a whole batch merged alone: the same tables and summary, from its stored runs");
    REQUIRE(run_ramp("batch --merge " + (d / "whole") + " --no-plots --quiet --out " + (d / "again")).code == 0);
    CHECK(read_text(d / "again/tables.md") == read_text(d / "whole/tables.md"));
    CHECK(read_text(d / "again/summary.json") == read_text(d / "whole/summary.json"));
    CHECK(read_text(d / "again/runs.csv") == read_text(d / "whole/runs.csv"));
  }
  {
    INFO("a missing shard: merged with a warning, marked incomplete");
    const Result m = run_ramp("batch --merge " + (d / "s1") + " " + (d / "s2") + " --no-plots --out " + (d / "part"));
    REQUIRE(m.code == 0);
    CHECK(m.err.find("6 of the batch's 16 runs are in none") != std::string::npos);
    CHECK(read_json(d / "part/summary.json")["batch"]["complete"] == false);
    CHECK(read_text(d / "part/tables.md").find("Incomplete") != std::string::npos);
  }
  {
    INFO("the same shard twice overlaps");
    const Result m = run_ramp("batch --merge " + (d / "s1") + " " + (d / "s1") + " --out " + (d / "bad"));
    CHECK(m.code == 2);
    CHECK(m.err.find("overlap") != std::string::npos);
    CHECK_FALSE(fs::exists(d / "bad"));
  }
  {
    INFO("a shard of another batch");
    REQUIRE(run_ramp("batch " + kScenarios + " --set duration=20 --seeds 1-5 --no-plots --quiet --shard 3/3 --out " +
                     (d / "other"))
                .code == 0);
    const Result m = run_ramp("batch --merge " + (d / "s1") + " " + (d / "s2") + " " + (d / "other") + " --out " + (d / "bad"));
    CHECK(m.code == 2);
    CHECK(m.err.find("different batches") != std::string::npos);
    CHECK(m.err.find("seeds 1-5") != std::string::npos);
    CHECK_FALSE(fs::exists(d / "bad"));
  }
  {
    INFO("a folder that is not a batch's");
    const Result m = run_ramp("batch --merge " + (d / "s1") + " " + (d / "nowhere") + " --out " + (d / "bad"));
    CHECK(m.code == 2);
    CHECK_FALSE(fs::exists(d / "bad"));
  }
}

TEST_CASE("the tables' statistics match an independent computation from runs.csv", "[batch]") {
  TempDir d;
  const Result r = run_ramp("batch " + kScenarios + kShort + " --out " + (d / "b"));
  REQUIRE(r.code == 0);
  const Csv csv = read_csv(d / "b/runs.csv");
  const json summary = read_json(d / "b/summary.json");
  const std::string tables = read_text(d / "b/tables.md");
  std::size_t goal_groups = 0;
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t m = 0; m < 2; ++m) {
      const json& g = summary["scenarios"][s]["modes"][m];
      const std::string scenario = summary["scenarios"][s]["name"], mode = g["mode"];
      INFO(scenario << " " << mode);
      std::vector<double> t, switches;
      std::map<std::string, int> outcomes;
      double cycles = 0, cycle_sum = 0;  // planning cycles pooled over the goal runs
      std::vector<std::array<double, 3>> per_run;  // n, mean, sd
      for (std::size_t i = 0; i < csv.rows.size(); ++i) {
        if (csv.at(i, "scenario") != scenario || csv.at(i, "mode") != mode) continue;
        ++outcomes[csv.at(i, "outcome")];
        if (csv.at(i, "outcome") != "goal") continue;
        t.push_back(num(csv.at(i, "time_to_goal")));
        switches.push_back(num(csv.at(i, "trajectory_switches")));
        const double n = num(csv.at(i, "planning_cycle_ms.n")), mean = num(csv.at(i, "planning_cycle_ms.mean"));
        per_run.push_back({n, mean, num(csv.at(i, "planning_cycle_ms.sd"))});
        cycles += n;
        cycle_sum += n * mean;
      }
      CHECK(g["runs"] == 4);
      for (const auto& [o, n] : outcomes) CHECK(g["outcomes"][o] == n);
      CHECK(g["rates"]["success"].get<double>() == Approx(outcomes["goal"] / 4.0));
      CHECK(g["rates"]["collision"].get<double>() == Approx(outcomes["collision"] / 4.0));
      const json& tt = g["over_goal_runs"]["time_to_goal"];
      CHECK(tt["n"] == t.size());
      if (t.size() < 2) continue;
      ++goal_groups;
      const double mean = std::accumulate(t.begin(), t.end(), 0.0) / t.size();
      double ss = 0;
      for (double v : t) ss += (v - mean) * (v - mean);
      const double sd = std::sqrt(ss / (t.size() - 1));
      const double half = t975(t.size() - 1) * sd / std::sqrt(double(t.size()));
      CHECK(tt["mean"].get<double>() == Approx(mean).epsilon(1e-12));
      CHECK(tt["sd"].get<double>() == Approx(sd).epsilon(1e-12));
      CHECK(tt["ci95"][0].get<double>() == Approx(mean - half).epsilon(1e-4));
      CHECK(tt["ci95"][1].get<double>() == Approx(mean + half).epsilon(1e-4));
      const double sw = std::accumulate(switches.begin(), switches.end(), 0.0) / switches.size();
      CHECK(g["over_goal_runs"]["trajectory_switches"]["mean"].get<double>() == Approx(sw).epsilon(1e-12));
      // planning-cycle time over every cycle: the pooled mean and sd
      const double pm = cycle_sum / cycles;
      double pss = 0;
      for (const auto& [n, m1, s1] : per_run) pss += (n - 1) * s1 * s1 + n * (m1 - pm) * (m1 - pm);
      CHECK(g["planning_cycle_ms"]["cycles"] == cycles);
      CHECK(g["planning_cycle_ms"]["mean"].get<double>() == Approx(pm).epsilon(1e-9));
      CHECK(g["planning_cycle_ms"]["sd"].get<double>() == Approx(std::sqrt(pss / (cycles - 1))).epsilon(1e-9));
      // Table I of this scenario shows the same mean and sd
      const std::size_t section = tables.find("## " + scenario + "\n");
      REQUIRE(section != std::string::npos);
      const std::string table_one = tables.substr(section, tables.find("### Table II", section) - section);
      CHECK(table_one.find("| " + fixed(mean, 2) + " s |") != std::string::npos);
      CHECK(table_one.find("| " + fixed(sd, 2) + " s |") != std::string::npos);
    }
  CHECK(goal_groups >= 1);  // the empty world is crossed in every mode
  // the paper's figures stand beside ours for the paper's scenario
  CHECK(tables.find("| 22.72 s |") != std::string::npos);
  CHECK(tables.find("| 35.31 s |") != std::string::npos);
  CHECK(tables.find("| 44 ms |") != std::string::npos);
  CHECK(tables.find("| 221 |") != std::string::npos);
}

TEST_CASE("a run that fails, crashes or hangs is recorded and the batch goes on", "[batch]") {
  TempDir d;
  const std::string batch = "batch scenarios/paper-three-dynamic.yaml --modes hybrid --seeds 1-5 --set duration=5 "
                            "--no-plots --jobs 2 --run-timeout 10";  // far beyond the ~10 ms a 5 s run takes
  REQUIRE(run_ramp(batch + " --quiet --out " + (d / "clean")).code == 0);
  const Csv clean = read_csv(d / "clean/runs.csv");

  SECTION("forked runs: error, crash and hang") {
    ScopedEnv fault("RAMP_BATCH_FAULT", "error@2,crash@3,hang@4");
    const Result r = run_ramp(batch + " --out " + (d / "b"));
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.out.find("3 runs failed") != std::string::npos);
    // Two workers, then one in place of the crashed one, and one in place of the hung one if
    // a run was still left to give it: three or four, each measured.
    INFO(r.out);
    const std::size_t at = r.out.find(" worker processes started, the largest resident memory of one ");
    REQUIRE(at != std::string::npos);
    const int started = std::atoi(r.out.c_str() + r.out.rfind("batch: ", at) + 7);
    CHECK((started == 3 || started == 4));
    CHECK(std::atof(r.out.c_str() + r.out.find("of one ", at) + 7) > 1.0);  // [MiB]
    const Csv csv = read_csv(d / "b/runs.csv");
    REQUIRE(csv.rows.size() == 5);
    CHECK(csv.at(1, "outcome") == "error");
    CHECK(csv.at(1, "failure").find("RAMP_BATCH_FAULT") != std::string::npos);
    CHECK(csv.at(2, "outcome") == "crashed");
    CHECK(csv.at(2, "failure").find("signal") != std::string::npos);
    CHECK(csv.at(3, "outcome") == "hung");
    CHECK(csv.at(3, "failure").find("10 s") != std::string::npos);
    for (std::size_t i : {1u, 2u, 3u}) {
      CHECK(csv.at(i, "trace_hash").empty());
      CHECK(csv.at(i, "seed") == std::to_string(i + 1));
    }
    for (std::size_t i : {0u, 4u}) {  // the others ran as in the clean batch
      CHECK(csv.at(i, "failure").empty());
      CHECK(csv.at(i, "trace_hash") == clean.at(i, "trace_hash"));
    }
    const json g = read_json(d / "b/summary.json")["scenarios"][0]["modes"][0];
    CHECK(g["outcomes"]["error"] == 1);
    CHECK(g["outcomes"]["crashed"] == 1);
    CHECK(g["outcomes"]["hung"] == 1);
    CHECK(g["rates"]["failed"].get<double>() == Approx(0.6));
    CHECK(read_text(d / "b/tables.md").find("| planner faults; failed runs (error, hung, crashed) | 0; 1, 1, 1 |") != std::string::npos);
  }
  SECTION("threads: an error and a hang (a crash would end the batch)") {
    ScopedEnv fault("RAMP_BATCH_FAULT", "error@2,hang@4");
    const Result r = run_ramp(batch + " --isolation thread --quiet --out " + (d / "t"));
    INFO(r.err);
    REQUIRE(r.code == 0);
    const Csv csv = read_csv(d / "t/runs.csv");
    CHECK(csv.at(1, "outcome") == "error");
    CHECK(csv.at(3, "outcome") == "hung");
    CHECK(csv.at(4, "trace_hash") == clean.at(4, "trace_hash"));
  }
}

TEST_CASE("a batch of the modes `all` runs every mode of the build, in the registry's order", "[batch]") {
  TempDir d;
  const Result r = run_ramp("batch scenarios/empty.yaml --modes all --seeds 1-1 --set duration=3 --no-plots --out " +
                            (d / "all"));
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::vector<std::string> want;
  for (const ramp::planner::PlannerEntry& e : ramp::planner::planner_registry())
    if (e.make) want.push_back(e.name);
  REQUIRE(want.size() >= 5);  // hybrid, holonomic, direct, oracle, dwa (and ompl when built)
  CHECK(read_json(d / "all/summary.json")["batch"]["definition"]["modes"].get<std::vector<std::string>>() == want);
  CHECK(read_csv(d / "all/runs.csv").rows.size() == want.size());
  CHECK(r.out.find("worker processes started, the largest resident memory of one ") != std::string::npos);
  CHECK(run_ramp("batch scenarios/empty.yaml --modes all,hybrid --seeds 1-1 --out " + (d / "x")).code == 2);
}

TEST_CASE("plots are PNG files, when the plotting fails the tables are still written and the exit is 1", "[batch]") {
  TempDir d;
  const std::string batch = "batch scenarios/empty.yaml --seeds 1-3 --set duration=20 --quiet --out ";
  SECTION("plots") {
    const Result r = run_ramp(batch + (d / "b"));
    INFO(r.err);
    REQUIRE(r.code == 0);
    for (const char* png : {"time_to_goal.png", "planning_cycle_ms.png", "control_cycle_s.png", "paths-empty.png"}) {
      INFO(png);
      REQUIRE(fs::exists(fs::path(d / "b") / png));
      CHECK(read_text(fs::path(d / "b") / png).substr(0, 8) == "\x89PNG\r\n\x1a\n");
    }
  }
  SECTION("no Python") {
    ScopedEnv python("RAMP_PYTHON", "/nonexistent/python3");
    const Result r = run_ramp(batch + (d / "b"));
    CHECK(r.code == 1);
    CHECK(r.err.find("plots failed") != std::string::npos);
    CHECK(fs::exists(fs::path(d / "b") / "tables.md"));
    CHECK(read_csv(d / "b/runs.csv").rows.size() == 6);
  }
  SECTION("the script fails") {
    ScopedEnv python("RAMP_PYTHON", "/bin/false");
    const Result r = run_ramp(batch + (d / "b"));
    CHECK(r.code == 1);
    CHECK(r.err.find("plots failed") != std::string::npos);
    CHECK(fs::exists(fs::path(d / "b") / "summary.json"));
  }
}

TEST_CASE("progress goes to stderr as plain lines when it is not a terminal", "[batch]") {
  TempDir d;
  const Result r = run_ramp("batch scenarios/empty.yaml --seeds 1-2 --set duration=2 --no-plots --out " + (d / "b"));
  REQUIRE(r.code == 0);
  CHECK(r.err.find("1 scenario x 2 modes x 2 seeds = 4 runs") != std::string::npos);
  CHECK(r.err.find("batch: 4/4 runs") != std::string::npos);
  CHECK(r.err.find('\r') == std::string::npos);
  CHECK(r.out.find("batch: 4 runs in") != std::string::npos);
}

TEST_CASE("bad usage exits 2 before anything runs and writes nothing", "[batch]") {
  TempDir d;
  std::ofstream(d / "bad.yaml") << "name: bad\nworld: {size: [3, 3]}\nrobot:\n  start: [0, 0, 0]\n  goal: [1, 1]\n  speed: 3\n";
  std::ofstream(d / "file") << "x";
  const std::string ok = "scenarios/empty.yaml --seeds 1-2 --no-plots";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"batch", "SCENARIO"},
      {"batch " + ok + " --modes hybrid,sideways", "sideways"},
      {"batch " + ok + " --modes hybrid,hybrid", "twice"},
      {"batch scenarios/empty.yaml --seeds 5-2", "after the last"},
      {"batch scenarios/empty.yaml --seeds 1:4", "not a seed range"},
      {"batch scenarios/empty.yaml --runs 0", "--runs"},
      {"batch scenarios/empty.yaml --runs 3 --seeds 1-3", "excludes"},
      {"batch " + ok + " --shard 3/2", "1 <= I <= N"},
      {"batch " + ok + " --shard 0/2", "1 <= I <= N"},
      {"batch " + ok + " --shard 1/0", "1 <= I <= N"},
      {"batch " + ok + " --shard half", "not I/N"},
      {"batch " + ok + " --jobs 0", "--jobs"},
      {"batch " + ok + " --set planner.no_such_key=1", "no_such_key"},
      {"batch " + (d / "bad.yaml") + " --seeds 1-2", "bad.yaml:6:3:"},
      {"batch " + (d / "missing.yaml") + " --seeds 1-2", "missing.yaml"},
      {"batch scenarios/empty.yaml scenarios/empty.yaml --seeds 1-2", "already in the batch"},
      {"batch " + ok + " --isolation fibre", "fibre"},
      {"batch " + ok + " --run-timeout -1", "--run-timeout"},
      {"batch --merge " + (d / "nowhere"), "nowhere"},
      {"batch --merge " + (d / "file"), "file"},
      {"batch scenarios/empty.yaml --merge " + (d / "nowhere"), "excludes"},
  };
  for (const auto& [args, says] : cases) {
    INFO(args);
    const Result r = run_ramp(args + " --out " + (d / "out"));
    CHECK(r.code == 2);
    CHECK(r.err.find(says) != std::string::npos);
    CHECK_FALSE(fs::exists(d / "out"));
  }
  const Result r = run_ramp("batch " + ok + " --out " + (d / "file"));
  CHECK(r.code == 2);
  CHECK(r.err.find("not a folder") != std::string::npos);
  {
    ScopedEnv fault("RAMP_BATCH_FAULT", "explode@1");
    const Result f = run_ramp("batch " + ok + " --out " + (d / "out"));
    CHECK(f.code == 2);
    CHECK(f.err.find("RAMP_BATCH_FAULT") != std::string::npos);
    CHECK_FALSE(fs::exists(d / "out"));
  }
}
