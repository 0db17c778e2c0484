#include "app/cli.hpp"

#include <cstdio>
#include <exception>

#include "app/commands.hpp"

namespace ramp::app {

int main(int argc, char** argv) {
  CLI::App app{"ramp: the RAMP-H real-time adaptive non-holonomic motion planner and its Box2D testbed"};
  app.require_subcommand(1);
  Action action;
  add_run_command(app, action);
  add_validate_command(app, action);
  add_batch_command(app, action);
  add_sim_ros_command(app, action);
  add_bridge_command(app, action);
  add_schema_command(app, action);
  add_generate_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "ramp: %s\nRun `ramp --help` or `ramp SUBCOMMAND --help`.\n", e.what());
    return kExitBadInput;
  }
  try {
    return action ? action() : kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ramp: internal error: %s\n", e.what());
    return kExitInternal;
  }
}

}  // namespace ramp::app
