#pragma once
// How a planner parameter is documented and checked: the entries of every for_each_param().

namespace ramp::planner {

struct ParamInfo {
  const char* key;   ///< key under `planner:` (or under a planner's own block)
  const char* unit;  ///< e.g. "s", "m/s", "" for counts
  const char* doc;   ///< one line
  double min;        ///< smallest allowed value (inclusive)
  double max;        ///< largest allowed value (inclusive)
};

}  // namespace ramp::planner
