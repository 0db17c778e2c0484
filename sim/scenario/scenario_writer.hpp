#pragma once
// A scenario as YAML, written through the format's tables: every required key, and every
// other key whose value differs from its default (an obstacle's shape and limits default to
// the robot's). Numbers are written in their shortest exact form, so loading the text gives
// the same scenario back. `ramp generate` writes generated scenes with it.

#include <string>

#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

/// The scenario as a YAML document, top-level keys one per line, obstacles one per line.
/// `comment` (without '#'), if not empty, is its first lines.
std::string scenario_yaml(const Scenario& s, const std::string& comment = "");

}  // namespace ramp::sim
