#include "app/batch_scenes.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/output.hpp"
#include "sim/scenario/generators/registry.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/scenario_writer.hpp"

namespace ramp::app {
namespace {

bool print(const sim::LoadResult& r) {
  for (const auto& e : r.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
  return r.errors.empty();
}

/// Load by `load(overrides)` once per mode; false at the first that fails.
template <class Load>
bool load_modes(const BatchSpec& spec, Load&& load, std::vector<sim::Scenario>& out) {
  out.clear();
  for (const auto& mode : spec.modes) {
    std::vector<std::string> overrides = spec.sets;
    overrides.push_back("planner.mode=" + mode);
    sim::LoadResult r = load(overrides);
    if (!print(r)) return false;
    out.push_back(std::move(*r.scenario));
  }
  return true;
}

/// The scene of `seed` of a generated family, loaded in each mode.
bool generated(const sim::gen::GenSpec& g, std::uint64_t seed, const BatchSpec& spec, std::vector<sim::Scenario>& out) {
  const sim::gen::Generated scene = g.family->generate(seed, g.sets, g.text);
  for (const auto& e : scene.errors) std::fprintf(stderr, "%s\n", e.str().c_str());
  if (!scene.scene) return false;
  const std::string yaml = sim::scenario_yaml(*scene.scene);
  const std::string label = g.text + " (seed " + std::to_string(seed) + ")";
  return load_modes(spec, [&](const auto& o) { return sim::load_scenario_text(yaml, label, o); }, out);
}

}  // namespace

bool load_batch_scenario(const std::string& arg, const BatchSpec& spec, BatchScenario& out) {
  if (!sim::gen::is_gen_spec(arg)) {
    out.file = resolve_scenario_path(arg);
    if (!load_modes(spec, [&](const auto& o) { return sim::load_scenario_file(out.file, o); }, out.modes)) return false;
    std::ifstream in(out.file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    out.content_hash = fnv1a_hex(s.str());
    return true;
  }
  sim::gen::GenSpec g;
  std::string why;
  if (!sim::gen::parse_gen_spec(arg, g, why)) {
    std::fprintf(stderr, "%s\n", why.c_str());
    return false;
  }
  out.file = arg;
  out.content_hash = fnv1a_hex(arg);
  return generated(g, spec.seeds.first, spec, out.modes);
}

bool generate_batch_scenes(BatchSpec& spec, const std::vector<RunSpec>& runs) {
  for (const RunSpec& r : runs) {
    BatchScenario& bs = spec.scenarios[r.scenario];
    if (!sim::gen::is_gen_spec(bs.file) || bs.seeds.count(r.seed)) continue;
    sim::gen::GenSpec g;
    std::string why;
    sim::gen::parse_gen_spec(bs.file, g, why);  // parsed once already
    if (!generated(g, r.seed, spec, bs.seeds[r.seed])) return false;
  }
  return true;
}

}  // namespace ramp::app
