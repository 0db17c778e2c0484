#pragma once
// summary.json of a run (../CLI.md) and its flattened form (one CSV row per run in batches).

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/run_summary.hpp"

namespace ramp::app {

/// JSON that keeps the order in which keys were written (CLI.md's order for summaries).
using Json = nlohmann::ordered_json;

Json summary_to_json(const sim::RunSummary& s);

/// Moments as JSON: mean, sd, and with `full` also p50, p99, max; then n.
Json moments_json(const sim::Moments& m, bool full);

/// Nested objects flattened with '.', e.g. "planning_cycle_ms.p99", in document order.
std::vector<std::pair<std::string, Json>> flatten(const Json& j);

}  // namespace ramp::app
