// `ramp generate FAMILY --seed N [--set KNOB=VALUE ...] [--out FILE]`: write a generated scene
// as a scenario YAML (standard output by default); `ramp generate --list`: the families and
// their knobs. Exit codes: 0 written; 2 bad input (unknown family or knob, a knob out of its
// range, knobs that leave no valid scene): nothing written; 1 internal error.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "sim/scenario/generators/registry.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/scenario_writer.hpp"

namespace ramp::app {

namespace {

struct GenerateArgs {
  std::string family;
  std::uint64_t seed{1};
  std::vector<std::string> sets;
  std::string out;
  bool list{false};
};

int generate(const GenerateArgs& a) {
  if (a.list) {
    std::fputs(sim::gen::families_text().c_str(), stdout);
    return kExitOk;
  }
  if (a.family.empty()) {
    std::fprintf(stderr, "ramp generate: give a FAMILY (one of %s), or --list\n", sim::gen::family_names().c_str());
    return kExitBadInput;
  }
  const sim::gen::Family* family = sim::gen::find_family(a.family);
  if (!family) {
    std::fprintf(stderr, "ramp generate: unknown family '%s' (one of %s)\n", a.family.c_str(),
                 sim::gen::family_names().c_str());
    return kExitBadInput;
  }
  if (!a.out.empty() && std::filesystem::is_directory(a.out)) {
    std::fprintf(stderr, "ramp generate: --out %s: is a folder, give a file name\n", a.out.c_str());
    return kExitBadInput;
  }
  const sim::gen::Generated g = family->generate(a.seed, a.sets, "--set");
  for (const auto& e : g.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
  if (!g.scene) return kExitBadInput;
  const std::string yaml = sim::scenario_yaml(*g.scene);
  // A generated scene is a scenario like any other: it must load.
  const sim::LoadResult check = sim::load_scenario_text(yaml, a.out.empty() ? "<stdout>" : a.out);
  if (!check.errors.empty()) {
    for (const auto& e : check.errors) std::fprintf(stderr, "ramp generate: internal error: %s\n", e.str().c_str());
    return kExitInternal;
  }
  if (a.out.empty()) {
    std::fputs(yaml.c_str(), stdout);
    return std::fflush(stdout) == 0 ? kExitOk : kExitInternal;
  }
  write_file_atomic(a.out, yaml);
  return kExitOk;
}

}  // namespace

void add_generate_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<GenerateArgs>();
  auto* cmd = app.add_subcommand(
      "generate",
      "Write a generated scene of a FAMILY as a scenario YAML: the same seed and knobs give the same file; its "
      "start and goal are free and joined past the static obstacles. `ramp generate --list` lists the families "
      "and their knobs; in `ramp batch`, `gen:FAMILY[:KNOB=VALUE,...]` runs the scene of each seed");
  cmd->add_option("FAMILY", a->family, "crossing, head-on, crowd, clutter, warehouse or doorway");
  cmd->add_option("--seed", a->seed, "seed of the scene and of its run (default 1)");
  cmd->add_option("--set", a->sets, "KNOB=VALUE: set one of the family's knobs (repeatable; see --list)")
      ->allow_extra_args(false);
  cmd->add_option("--out", a->out, "write to FILE instead of standard output");
  cmd->add_flag("--list", a->list, "list the families and their knobs (unit, default, range)");
  cmd->callback([&action, a] { action = [a] { return generate(*a); }; });
}

}  // namespace ramp::app
