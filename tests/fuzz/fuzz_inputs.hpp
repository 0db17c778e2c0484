#pragma once
// What the fuzz targets (tests/fuzz/) and the regression test of their findings
// (tests/scenario/test_fuzz_regressions.cpp) run on an input, and what every result must keep:
// a scenario exactly when there is no error, at most 50 errors, each at a real position with a
// message; a scenario that loads is written back by the YAML writer as one that loads to the
// same text. A violation is reported through `fail`.

#include <string>
#include <vector>

#include "sim/scenario/generators/registry.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/scenario_writer.hpp"

namespace ramp::fuzz {

/// The scenario the overrides target applies its lines to.
inline const char* const kOverridesBase =
    "name: base\n"
    "world: {size: [4, 4], margin: 0.5}\n"
    "robot: {start: [0.5, 0.5, 0], goal: [3.5, 3.5], limits: {v: 0.3}}\n"
    "obstacles:\n"
    "  - name: ob1\n"
    "    start: [3, 1, 1.57]\n"
    "    script: [{wait: 1}, {s_motion: {speed: [0.2, 0.3], rate: [0.5, 0.8], switch: [2, 3], time: 10}}]\n"
    "  - {name: wall, shape: {box: [0.2, 1]}, start: [2, 2.5, 0], static: true}\n"
    "planner: {population: 3}\n"
    "bridge: {obstacle_odom: {ob1: /ob1/odom}}\n";

/// Each line of `text` (at most 16).
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size() && out.size() < 16) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

template <class Fail>
void check(const sim::LoadResult& r, Fail&& fail) {
  if (r.scenario.has_value() != r.errors.empty()) fail("a scenario exactly when there is no error");
  if (r.errors.size() > 50) fail("at most 50 errors");
  for (const auto& e : r.errors) {
    if (e.line < 1 || e.column < 1) fail("errors at LINE >= 1, COLUMN >= 1");
    if (e.message.empty() || e.file.empty()) fail("errors name a file and say something");
  }
  if (!r.scenario) return;
  const std::string text = sim::scenario_yaml(*r.scenario);
  const sim::LoadResult back = sim::load_scenario_text(text, "written.yaml");
  if (!back.scenario) fail(("a scenario written back loads: " + back.errors.front().str()).c_str());
  else if (sim::scenario_yaml(*back.scenario) != text) fail("a scenario written back loads to the same text");
}

/// The loader target: the input as a scenario file.
template <class Fail>
void run_loader(const std::string& input, Fail&& fail) {
  check(sim::load_scenario_text(input, "fuzz.yaml"), fail);
}

/// The overrides target: each line of the input as a --set override of kOverridesBase.
template <class Fail>
void run_overrides(const std::string& input, Fail&& fail) {
  check(sim::load_scenario_text(kOverridesBase, "base.yaml", lines(input)), fail);
}

/// The generators target: the first byte picks the family, the next eight the seed, each
/// further line is a KNOB=VALUE; the scene must load, or errors must say why there is none.
template <class Fail>
void run_generate(const std::string& input, Fail&& fail) {
  if (input.size() < 9) return;
  const auto& families = sim::gen::families();
  const sim::gen::Family& f = families[static_cast<unsigned char>(input[0]) % families.size()];
  std::uint64_t seed = 0;
  for (int i = 1; i <= 8; ++i) seed = seed << 8 | static_cast<unsigned char>(input[static_cast<std::size_t>(i)]);
  std::vector<std::string> knobs;
  for (const std::string& l : lines(input.substr(9)))
    if (!l.empty()) knobs.push_back(l);
  const sim::gen::Generated g = f.generate(seed, knobs, "--set");
  if (g.scene.has_value() == !g.errors.empty()) fail("a scene exactly when there is no error");
  if (g.scene) check(sim::load_scenario_text(sim::scenario_yaml(*g.scene), "gen.yaml"), fail);
}

}  // namespace ramp::fuzz
