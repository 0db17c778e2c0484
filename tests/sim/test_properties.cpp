// Property tests over generated scenes (DESIGN rule 8): for every registered mode, over scenes
// of every generator family, a share of them under the hostile conditions, every run keeps what
// tests/sim/run_checks.hpp says (no planner fault, no NaN, commands within the robot's speed
// limits, accelerations within its limits away from contacts) and gives the same trace hash
// twice. RAMP_PROPERTY_SCENES sets the scenes per mode (default 24: 4 of each family, every
// third with hostile conditions; ompl and the oracle, slower, take the first half, the oracle
// with a search budget of kOracleExpansions); a failure names the family, the seed and the mode.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "run_checks.hpp"
#include "sim/scenario/generators/registry.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/scenario_writer.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

namespace {

/// Scenes per mode: RAMP_PROPERTY_SCENES, else 24.
int scene_count() {
  const char* env = std::getenv("RAMP_PROPERTY_SCENES");
  return env && std::atoi(env) > 0 ? std::atoi(env) : 24;
}

constexpr double kMaxDuration = 40.0;  ///< [s] each run is cut here: the properties hold or break early
/// The oracle's search budget here (its default is 10^6): proving that a doorway or warehouse
/// scene has no way through takes 10^5 expansions 7-27 s on the test machine; 5000 take ~1 s.
constexpr int kOracleExpansions = 5000;

/// Moderate hostile conditions, the levels of scenarios/hostile-three-dynamic.yaml, the jump sooner.
const std::vector<std::string> kHostile{
    "hostile.dropout=0.2",          "hostile.latency=0.2",          "hostile.noise.position=0.03",
    "hostile.noise.heading=0.05",   "hostile.noise.speed=0.03",     "hostile.noise.turn_rate=0.05",
    "hostile.halts.rate=0.05",      "hostile.halts.time=2",         "hostile.reversals.rate=0.03",
    "hostile.reversals.time=1.5",   "hostile.odometry_jump.at=6",   "hostile.odometry_jump.dx=0.1",
    "hostile.odometry_jump.dy=-0.05", "hostile.odometry_jump.dtheta=0.05"};

/// Every scene (`share` 1) or the first half of them (2) in `mode`.
void check_mode(const std::string& mode, int share = 1) {
  const int n = std::max(1, scene_count() / share);
  const auto& families = gen::families();
  int runs = 0;
  for (int i = 0; i < n; ++i) {
    const gen::Family& f = families[i % families.size()];
    const std::uint64_t seed = 1 + i / families.size();
    const gen::Generated g = f.generate(seed, {}, std::string("gen:") + f.name);
    REQUIRE(g.scene.has_value());
    // The scene through its YAML, as `ramp batch gen:FAMILY --set ...` runs it.
    std::vector<std::string> sets{"planner.mode=" + mode, "duration=" + std::to_string(int(kMaxDuration)),
                                  "planner.oracle.max_expansions=" + std::to_string(kOracleExpansions)};
    if (i % 3 == 2) sets.insert(sets.end(), kHostile.begin(), kHostile.end());
    std::string command = std::string("ramp batch gen:") + f.name + " --seeds " + std::to_string(seed) + "-" +
                          std::to_string(seed) + " --modes " + mode;
    for (const std::string& k : sets)
      if (k.rfind("planner.mode=", 0) != 0) command += " --set " + k;
    INFO("family " << f.name << ", seed " << seed << ", mode " << mode << (i % 3 == 2 ? ", hostile conditions" : ""));
    INFO("again: " << command);
    const LoadResult loaded = load_scenario_text(scenario_yaml(*g.scene), std::string("gen:") + f.name, sets);
    for (const auto& e : loaded.errors) FAIL(e.str());
    const Scenario& sc = *loaded.scenario;
    const RunResult a = run_scenario(sc);
    check_run(sc, a);
    const RunResult b = run_scenario(sc);
    CHECK(a.summary.trace_hash == b.summary.trace_hash);
    CHECK(a.summary.outcome == b.summary.outcome);
    runs += 2;
  }
  CHECK(runs == 2 * n);
}

}  // namespace

// One case per mode, so that ctest -j runs them side by side; the last case checks that every
// registered mode has one.
const std::set<std::string> kCovered{"hybrid", "holonomic", "direct", "dwa", "ompl", "oracle"};

TEST_CASE("properties over generated scenes: hybrid", "[properties]") { check_mode("hybrid"); }
TEST_CASE("properties over generated scenes: holonomic", "[properties]") { check_mode("holonomic"); }
TEST_CASE("properties over generated scenes: direct", "[properties]") { check_mode("direct"); }
TEST_CASE("properties over generated scenes: dwa", "[properties]") { check_mode("dwa"); }
TEST_CASE("properties over generated scenes: ompl", "[properties]") {
  const planner::PlannerEntry* e = planner::find_planner("ompl");
  if (e && e->make) check_mode("ompl", 2);
}
TEST_CASE("properties over generated scenes: oracle", "[properties]") { check_mode("oracle", 2); }

TEST_CASE("properties over generated scenes: every registered mode has its case", "[properties]") {
  for (const auto& e : planner::planner_registry()) {
    INFO("mode " << e.name << ": add a TEST_CASE for it in tests/sim/test_properties.cpp");
    CHECK(kCovered.count(e.name) == 1);
  }
}
