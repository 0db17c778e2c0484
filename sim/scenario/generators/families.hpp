#pragma once
// The families of generated scenes, one file each; registry.hpp lists them.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario/format_tree.hpp"
#include "sim/scenario/generators/family.hpp"

namespace ramp::sim::gen {

/// crossing: traffic crossing the robot's path. The scene of `seed` with knobs from `sets` (errors name `label`).
Generated crossing(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label);
const format::Block& crossing_knobs();

/// head-on: obstacles meeting the robot in a walled corridor. The scene of `seed` with knobs from `sets` (errors name `label`).
Generated head_on(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label);
const format::Block& head_on_knobs();

/// crowd: obstacles in S-like motion all around. The scene of `seed` with knobs from `sets` (errors name `label`).
Generated crowd(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label);
const format::Block& crowd_knobs();

/// clutter: static clutter with movers among it. The scene of `seed` with knobs from `sets` (errors name `label`).
Generated clutter(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label);
const format::Block& clutter_knobs();

/// warehouse: racks, aisles and carts. The scene of `seed` with knobs from `sets` (errors name `label`).
Generated warehouse(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label);
const format::Block& warehouse_knobs();

/// doorway: a wall with a door, movers coming through it. The scene of `seed` with knobs from `sets` (errors name `label`).
Generated doorway(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label);
const format::Block& doorway_knobs();

}  // namespace ramp::sim::gen
