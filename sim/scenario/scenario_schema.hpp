#pragma once
// The shape of a scenario document (SCENARIO_FORMAT.md): which keys each map allows and what
// their values are. The loader checks keys against it and --set overrides walk it.

#include <string>
#include <vector>

namespace ramp::sim::schema {

/// What a node of a scenario document is.
enum class Ctx {
  root, world, robot, limits, motion_error, obstacles, obstacle, planner, sim, shape, script, step,
  straight, turn, arc, s_motion, go_to,
  bridge,  ///< the hardware bridge's topics and rates
  names,   ///< a map keyed by obstacle names (bridge.obstacle_odom): any key, checked by the loader
  list,   ///< a list of numbers or of lists (pose, size, range, points, polygon)
  value,  ///< a scalar
};

/// Keys allowed in a map of this context, in the order of the documentation; empty if not a map
/// or if any key is allowed (open_map).
const std::vector<std::string>& keys(Ctx c);
bool is_map(Ctx c);
/// A map whose keys are names from the document (obstacle names), not fixed keys.
bool open_map(Ctx c);
bool is_list(Ctx c);
/// Context of the value of `key` in a map of context `c` (`key` must be one of keys(c)).
Ctx child(Ctx c, const std::string& key);
/// Context of the items of a list of context `c`.
Ctx item(Ctx c);
/// "a, b, c"
std::string join(const std::vector<std::string>& keys);
/// "unknown key 'k' in WHERE (did you mean 'key'? allowed: a, b, c)": the message for a key
/// not in `allowed`, suggesting the allowed key within a small edit distance, if any.
std::string unknown_key(const std::string& key, const std::string& where, const std::vector<std::string>& allowed);

}  // namespace ramp::sim::schema
