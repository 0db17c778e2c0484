#pragma once
// What for_each_param() tells about each parameter: its key, unit, one line of documentation and
// its allowed range. Shared by PlannerParams (planner/planner_params.hpp) and the planners'
// own blocks (e.g. planner/dwa/dwa_params.hpp).

namespace ramp::planner {

/// How a parameter may be documented and checked.
struct ParamInfo {
  const char* key;   ///< key under `planner:` (or under the planner's own block)
  const char* unit;  ///< e.g. "s", "m/s", "" for counts
  const char* doc;   ///< one line
  double min;        ///< smallest allowed value (inclusive)
  double max;        ///< largest allowed value (inclusive)
};

}  // namespace ramp::planner
