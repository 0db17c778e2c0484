#pragma once
// A batch's results on disk, written by a batch and read back by `--merge`:
//   runs.csv     one row per run: summary.json flattened and `failure` (a fixed header, then
//                the fields only some runs have, e.g. a planner's own figures)
//   runs.jsonl   the same rows as JSON lines, typed (what --merge reads)
//   paths.jsonl  the robot's ground-truth path of every run, for the paths plot
//   summary.json the batch (definition, id, shards, scenario set-ups) and per scenario and
//                mode: counts, rates and statistics
//   tables.md    Tables I and II beside the paper's, and the further measures

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/summary_json.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::app {

/// What a set of results belongs to.
struct BatchInfo {
  Json definition;                     ///< BatchSpec::definition()
  std::string id;                      ///< batch_id(definition)
  std::vector<std::string> scenarios;  ///< names, batch order
  std::vector<std::string> modes;      ///< batch order
  Json setups = Json::array();         ///< scenario_setup() of each scenario, batch order
  std::vector<std::string> shards;     ///< the shards held, e.g. {"1/2", "2/2"}; {"1/1"} for a whole batch
  std::size_t runs_in_batch{0};        ///< runs of the whole batch, all shards
};

/// One run's results.
struct RunRecord {
  std::size_t scenario{0};  ///< index into BatchInfo::scenarios
  std::size_t mode{0};      ///< index into BatchInfo::modes
  std::uint64_t seed{1};
  Json row;                 ///< summary fields + "failure"
  Json path;                ///< {"dt", "x", "y"}
};

/// Region, robot start and goal, and every obstacle's footprint at its start pose, with the
/// cycle rates: what the plots and tables need to know of a scenario.
Json scenario_setup(const sim::Scenario& scenario);

/// The fixed header of runs.csv.
std::vector<std::string> runs_csv_header();

/// runs.csv text: header, then one row per record in the given order.
std::string runs_csv(const std::vector<RunRecord>& records);

/// Sort by scenario, mode (both in batch order), seed.
void sort_records(std::vector<RunRecord>& records);

/// Write runs.csv, runs.jsonl, paths.jsonl, summary.json and tables.md into `dir` (made if
/// missing), each file atomically; with the mode `oracle`, every other run's row gains the
/// oracle's figures on its seed first (app/oracle_fields.hpp). Throws std::runtime_error naming a file it cannot write.
void write_results(const std::string& dir, const BatchInfo& info, const std::vector<RunRecord>& records);

/// Read a folder written by write_results. On failure returns false and says why.
bool read_results(const std::string& dir, BatchInfo& info, std::vector<RunRecord>& records, std::string& why);

/// Combine the results of shards of one batch. Refuses (false, why) folders of different
/// batches and runs held by two folders. `missing` gets the number of the batch's runs that
/// no folder holds.
bool merge_results(const std::vector<std::string>& dirs, BatchInfo& info, std::vector<RunRecord>& records,
                   std::size_t& missing, std::string& why);

}  // namespace ramp::app
