#pragma once
// The clairvoyant bound beside every run of a batch that includes the mode `oracle`: each
// other mode's run on a scenario and seed gains the oracle's figures on that same scenario and
// seed (runs.csv, runs.jsonl), from which tables.md reports time ratios and avoidable collisions.
//   oracle_time_to_goal   the oracle's time to goal [s], when it reached the goal
//   time_ratio_to_oracle  time_to_goal / oracle_time_to_goal, when both reached the goal
//   collision_avoidable   on a collision: true when the oracle found a collision-free
//                         trajectory on that seed (oracle_status `found`), else false

#include <string>
#include <vector>

#include "app/batch_results.hpp"

namespace ramp::app {

constexpr const char* kOracleMode = "oracle";

/// Adds (or replaces) the fields above in every record of a mode other than `oracle`; a batch
/// without the mode `oracle` is left as it is.
void add_oracle_fields(const BatchInfo& info, std::vector<RunRecord>& records);

}  // namespace ramp::app
