#pragma once
// The scenarios of a batch: a file loaded in each mode, or a generated family (`gen:FAMILY
// [:KNOB=VALUE,...]`, sim/scenario/generators/registry.hpp) whose scene of each seed is
// generated, written as YAML and loaded in each mode, in memory: no file on disk. Problems are
// printed as FILE:LINE:COLUMN: message on stderr.

#include <cstdint>
#include <string>
#include <vector>

#include "app/batch_spec.hpp"

namespace ramp::app {

/// `arg` (a file or a gen: spec) in each of spec.modes with spec.sets; false after printing
/// what is wrong. A generated family is loaded for its first seed, spec.seeds.first.
bool load_batch_scenario(const std::string& arg, const BatchSpec& spec, BatchScenario& out);

/// The scenes of the generated families for the seeds in `runs`; false after printing what is wrong.
bool generate_batch_scenes(BatchSpec& spec, const std::vector<RunSpec>& runs);

}  // namespace ramp::app
