#pragma once
// What a batch runs: scenarios x modes x seeds, in a fixed order, and the slice of it a
// shard takes. The order (scenarios as given, modes as given, seeds ascending) is the order
// of runs.csv and the list `--shard I/N` cuts into N equal contiguous parts.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/summary_json.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/text_hash.hpp"

namespace ramp::app {

struct SeedRange {
  std::uint64_t first{1};
  std::uint64_t last{10};
  std::size_t size() const { return static_cast<std::size_t>(last - first + 1); }
};

/// "A-B" with whole numbers 0 <= A <= B; on failure returns false and says why.
bool parse_seed_range(const std::string& text, SeedRange& range, std::string& why);

struct Shard {
  int index{1};  ///< 1-based
  int count{1};
  bool whole() const { return count == 1; }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// "I/N" with 1 <= I <= N; on failure returns false and says why.
bool parse_shard(const std::string& text, Shard& shard, std::string& why);

/// Runs [begin, end) of `total` that shard I/N takes: [floor((I-1) T / N), floor(I T / N)).
std::pair<std::size_t, std::size_t> shard_range(std::size_t total, const Shard& shard);

/// One scenario file, loaded once per mode (with the batch's --set overrides and planner.mode),
/// or a generated family (`gen:FAMILY[:KNOB=VALUE,...]`), whose every seed is a scene of its own.
struct BatchScenario {
  std::string file;                 ///< path as resolved, or the gen: spec as given
  std::string content_hash;         ///< FNV-1a of the file's bytes (of a gen: spec's text), 16 hex digits
  std::vector<sim::Scenario> modes; ///< one per batch mode, in batch order (generated: the first seed's scene)
  /// Generated: the scene of each seed the batch (or its shard) runs, one per mode.
  std::map<std::uint64_t, std::vector<sim::Scenario>> seeds;
  const std::string& name() const { return modes.front().name; }
  /// What the run of `mode` and `seed` runs.
  const sim::Scenario& scene(std::size_t mode, std::uint64_t seed) const {
    const auto it = seeds.find(seed);
    return it == seeds.end() ? modes[mode] : it->second[mode];
  }
};

struct BatchSpec {
  std::vector<BatchScenario> scenarios;
  std::vector<std::string> modes;
  SeedRange seeds;
  std::vector<std::string> sets;

  /// What identifies the batch (scenario names and contents, modes, seeds, overrides); shards
  /// of one batch have equal definitions whatever machine or folder they ran in.
  Json definition() const;
};

/// 16 hex digits of FNV-1a over `text`.
using sim::fnv1a_hex;

/// The batch id: fnv1a_hex of the definition's compact dump.
std::string batch_id(const Json& definition);

struct RunSpec {
  std::size_t scenario{0};  ///< index into BatchSpec::scenarios
  std::size_t mode{0};      ///< index into BatchSpec::modes
  std::uint64_t seed{1};
};

/// Every run of the batch, ordered by scenario, mode, seed.
std::vector<RunSpec> run_list(const BatchSpec& spec);

}  // namespace ramp::app
