// `ramp schema`: print the scenario format's JSON Schema (draft-07), generated from the
// format's tables, e.g. `ramp schema > scenario.schema.json` for an editor.

#include <cstdio>

#include "app/commands.hpp"
#include "sim/scenario/json_schema.hpp"

namespace ramp::app {

void add_schema_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "schema",
      "Print the scenario format's JSON Schema (draft-07) for editors: `ramp schema > scenario.schema.json`; "
      "scenarios/scenario.schema.json is a copy. The loader checks more than the schema can (see scenarios/README.md)");
  cmd->callback([&action] {
    action = [] {
      std::fputs(sim::scenario_json_schema().c_str(), stdout);
      return std::fflush(stdout) == 0 ? kExitOk : kExitInternal;
    };
  });
}

}  // namespace ramp::app
