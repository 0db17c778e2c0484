#pragma once
// Loading scenario files: strict, with FILE:LINE:COLUMN messages naming the key.

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

struct LoadError {
  std::string file;  ///< file name as given, or "--set" for an override
  int line{0};       ///< 1-based
  int column{0};     ///< 1-based
  std::string message;
  /// "FILE:LINE:COLUMN: message"
  std::string str() const;
};

struct LoadResult {
  std::optional<Scenario> scenario;  ///< set exactly when errors is empty
  std::vector<LoadError> errors;
};

/// Read, apply `overrides` ("dotted.path=VALUE", e.g. "planner.population=10",
/// "obstacles.0.start=[1,2,0]"), and check everything SCENARIO_FORMAT.md asks.
/// Never throws on bad input and never hangs: a problem is an entry in `errors`.
LoadResult load_scenario_file(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same from text in memory; `file` names it in messages.
LoadResult load_scenario_text(const std::string& text, const std::string& file,
                              const std::vector<std::string>& overrides = {});

}  // namespace ramp::sim
