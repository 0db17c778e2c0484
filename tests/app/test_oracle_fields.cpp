// The oracle's figures beside each run of a batch with the mode `oracle`
// (app/oracle_fields.hpp), and what the statistics make of them.

#include <catch2/catch.hpp>

#include "app/batch_stats.hpp"
#include "app/oracle_fields.hpp"

using namespace ramp::app;

namespace {

RunRecord record(std::size_t mode, std::uint64_t seed, const char* outcome, double time, const char* status = nullptr) {
  RunRecord r;
  r.mode = mode;
  r.seed = seed;
  r.row = {{"outcome", outcome}, {"time_to_goal", time}};
  if (status) r.row["oracle_status"] = status;
  return r;
}

BatchInfo info(std::vector<std::string> modes) {
  BatchInfo i;
  i.scenarios = {"s"};
  i.modes = std::move(modes);
  return i;
}

}  // namespace

TEST_CASE("each run gets the oracle's time and its ratio on the same seed, collisions are avoidable where the oracle "
          "found a way",
          "[batch][oracle]") {
  std::vector<RunRecord> r{record(1, 1, "goal", 10.0, "found"),     record(1, 2, "goal", 12.0, "found"),
                           record(1, 3, "timeout", 0.0, "none"),     record(0, 1, "goal", 15.0),
                           record(0, 2, "collision", 0.0),           record(0, 3, "collision", 0.0),
                           record(0, 4, "goal", 20.0)};
  const BatchInfo b = info({"hybrid", "oracle"});
  add_oracle_fields(b, r);
  CHECK(r[3].row["oracle_time_to_goal"] == 10.0);
  CHECK(r[3].row["time_ratio_to_oracle"].get<double>() == Approx(1.5));
  CHECK_FALSE(r[3].row.contains("collision_avoidable"));
  CHECK(r[4].row["collision_avoidable"] == true);   // seed 2: the oracle found a way
  CHECK(r[5].row["collision_avoidable"] == false);  // seed 3: it found none
  CHECK_FALSE(r[5].row.contains("oracle_time_to_goal"));
  CHECK_FALSE(r[6].row.contains("oracle_time_to_goal"));  // seed 4: no oracle run
  CHECK_FALSE(r[0].row.contains("time_ratio_to_oracle"));  // the oracle's own rows are left as they are

  const std::vector<GroupStats> g = group_stats(b, r);
  REQUIRE(g.size() == 2);
  CHECK(g[0].metric("time_ratio_to_oracle").n == 1);
  CHECK(g[0].avoidable_collisions == 1);
  CHECK(g[0].unshown_collisions == 1);
  CHECK(g[1].avoidable_collisions + g[1].unshown_collisions == 0);

  SECTION("applied again (a merge), the fields are recomputed, not doubled") {
    add_oracle_fields(b, r);
    CHECK(r[3].row["time_ratio_to_oracle"].get<double>() == Approx(1.5));
  }
  SECTION("without the mode oracle nothing is added") {
    std::vector<RunRecord> plain{record(0, 1, "goal", 15.0), record(1, 1, "collision", 0.0)};
    add_oracle_fields(info({"hybrid", "holonomic"}), plain);
    CHECK_FALSE(plain[0].row.contains("oracle_time_to_goal"));
    CHECK_FALSE(plain[1].row.contains("collision_avoidable"));
  }
}
