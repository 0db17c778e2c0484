// Determinism is a tested property (DESIGN rule 6): the same scenario, seed and binary give
// the same trace hash; a golden constant catches any change to the world or the planner.

#include <catch2/catch.hpp>

#include "sim/executive.hpp"
#include "sim/scenario/scenario_loader.hpp"

using namespace ramp::sim;

namespace {
Scenario load(const std::string& file, const std::vector<std::string>& sets = {}) {
  auto r = load_scenario_file(std::string(RAMP_SOURCE_DIR) + "/scenarios/" + file, sets);
  for (const auto& e : r.errors) FAIL(e.str());
  return *r.scenario;
}
}  // namespace

TEST_CASE("golden trace hash of the paper scenario in direct mode", "[determinism]") {
  // Update this constant only for a deliberate change of the world's behaviour, and say so in
  // the commit message.
  const auto r = run_scenario(load("paper-three-dynamic.yaml", {"planner.mode=direct"}));
  CHECK(r.summary.trace_hash == "afd698b3de444038");
}

TEST_CASE("two runs in one process give equal hashes, another seed of an S-motion scenario another", "[determinism]") {
  const Scenario a = load("paper-three-dynamic.yaml", {"planner.mode=direct", "duration=20"});
  const auto r1 = run_scenario(a);
  const auto r2 = run_scenario(a);
  CHECK(r1.summary.trace_hash == r2.summary.trace_hash);
  CHECK(r1.summary.physics_steps == r2.summary.physics_steps);
  const auto r3 = run_scenario(load("paper-three-dynamic.yaml", {"planner.mode=direct", "duration=20", "seed=2"}));
  CHECK(r3.summary.trace_hash != r1.summary.trace_hash);
}

TEST_CASE("golden trace hash of the paper scenario with the RAMP-H planner", "[determinism]") {
  // The planner's golden: update only for a deliberate change of the planner's behaviour.
  // The defaults (profile paper) are also the runs of results/paper/.
  const auto r = run_scenario(load("paper-three-dynamic.yaml"));
  CHECK(r.summary.trace_hash == "1d4696ab674f0afe");
  const auto h = run_scenario(load("paper-three-dynamic.yaml", {"planner.mode=holonomic"}));
  CHECK(h.summary.trace_hash == "6da0ed9d100b3b98");
}

TEST_CASE("golden trace hash of the tuned profile", "[determinism]") {
  const auto r = run_scenario(load("paper-three-dynamic.yaml", {"planner.profile=tuned"}));
  CHECK(r.summary.trace_hash == "79db303a3ffb8301");  // joint_dw (was da1f25f8dba8b8a9)
  const auto h = run_scenario(load("paper-three-dynamic.yaml", {"planner.mode=holonomic", "planner.profile=tuned"}));
  CHECK(h.summary.trace_hash == "6f15c545a2be1cbb");
}

TEST_CASE("a profile sets its keys unless a key is given later", "[determinism]") {
  // paper-three-dynamic.yaml says population: 3; a --set profile comes after the file.
  const auto tuned = load("paper-three-dynamic.yaml", {"planner.profile=tuned"});
  CHECK(tuned.planner.population == 48);
  CHECK(tuned.planner.modify.children_per_cycle == 60);
  CHECK(tuned.planner.collision.margin_growth == 0.05);
  CHECK(tuned.planner.cost.heading_weight == 0.05);
  CHECK(tuned.planner.prediction.w_eps == 100.0);
  CHECK(tuned.planner.tracking.keep_radius);
  CHECK_FALSE(load("paper-three-dynamic.yaml").planner.tracking.keep_radius);
  CHECK(load("paper-three-dynamic.yaml").planner.prediction.w_eps == 0.1);
  CHECK(tuned.planner.prediction.edges);
  CHECK_FALSE(load("paper-three-dynamic.yaml").planner.prediction.edges);
  CHECK(tuned.planner.cost.clearance_weight == 0.2);
  CHECK(tuned.planner.trajectory.curve_every_knot);
  CHECK_FALSE(load("paper-three-dynamic.yaml").planner.trajectory.curve_every_knot);
  // A profile is RAMP-H's: in another mode it sets nothing (dwa keeps its margin_growth 0.1).
  const auto dwa = load("paper-three-dynamic.yaml", {"planner.mode=dwa", "planner.profile=tuned"});
  CHECK(dwa.planner.collision.margin_growth == 0.1);
  CHECK(dwa.planner.population == 3);
  const auto later = load("paper-three-dynamic.yaml", {"planner.profile=tuned", "planner.population=7"});
  CHECK(later.planner.population == 7);
  CHECK(later.planner.modify.children_per_cycle == tuned.planner.modify.children_per_cycle);
  const auto earlier = load("paper-three-dynamic.yaml", {"planner.population=7", "planner.profile=tuned"});
  CHECK(earlier.planner.population == tuned.planner.population);
  const auto plain = load("paper-three-dynamic.yaml");
  CHECK(plain.planner.population == 3);
  CHECK(plain.planner.modify.children_per_cycle == 3);
}
