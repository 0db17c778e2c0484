#pragma once
// The JSON Schema (draft-07) of the scenario format, generated from the format's tables: what
// `ramp schema` prints and scenarios/scenario.schema.json holds, for editors with the YAML
// language server. It checks keys, types, ranges and forms; the loader checks more (convex
// polygons, bodies inside the world and apart at the start, distinct names and topics, rates
// that fit together, min <= max of ranges, finite numbers, integers written as integers).

#include <string>

namespace ramp::sim {

/// The schema as pretty-printed JSON text, ending in a newline.
std::string scenario_json_schema();

}  // namespace ramp::sim
