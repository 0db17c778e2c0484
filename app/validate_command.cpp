// `ramp validate SCENARIO.yaml...`: check files, print FILE:LINE:COLUMN: message per problem.

#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "sim/scenario/scenario_loader.hpp"

namespace ramp::app {

void add_validate_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("validate", "Check scenario files; print FILE:LINE:COLUMN: message for each problem");
  auto files = std::make_shared<std::vector<std::string>>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("SCENARIO", *files, "scenario files")->required();
  cmd->add_option("--set", *sets, "KEY=VALUE override, checked like the file (repeatable)")->allow_extra_args(false);
  cmd->add_flag("--quiet", *quiet, "print nothing but problems");
  cmd->callback([&action, files, sets, quiet] {
    action = [files, sets, quiet] {
      bool ok = true;
      for (const auto& f : *files) {
        const auto r = sim::load_scenario_file(resolve_scenario_path(f), *sets);
        for (const auto& e : r.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
        if (!r.errors.empty()) ok = false;
        else if (!*quiet) std::printf("%s: ok (%s, %zu obstacles)\n", f.c_str(), r.scenario->name.c_str(),
                                      r.scenario->obstacles.size());
      }
      return ok ? kExitOk : kExitBadInput;
    };
  });
}

}  // namespace ramp::app
