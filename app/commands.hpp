#pragma once
// Subcommands of `ramp`. Each adds itself to the CLI11 app and, when chosen, sets the exit
// code through `run` (0 success, 1 internal error, 2 bad input or usage, 3 run without goal).

#include <functional>

#include <CLI/CLI.hpp>

namespace ramp::app {

/// Work to do once parsing succeeded; returns the exit code.
using Action = std::function<int()>;

void add_run_command(CLI::App& app, Action& action);
void add_validate_command(CLI::App& app, Action& action);
void add_batch_command(CLI::App& app, Action& action);
void add_sim_ros_command(CLI::App& app, Action& action);
void add_bridge_command(CLI::App& app, Action& action);
void add_schema_command(CLI::App& app, Action& action);
void add_generate_command(CLI::App& app, Action& action);

/// Exit codes of ../CLI.md.
enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2, kExitNoGoal = 3 };

}  // namespace ramp::app
