// libFuzzer target: the `--set KEY=VALUE` parser. Each line of the input is one override,
// applied to a valid scenario with obstacles, a script and a bridge block; the result must
// keep the loader's promises (fuzz_checks.hpp). Build and run: scripts/fuzz.sh.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_checks.hpp"

namespace {

const char* const kBase =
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

constexpr std::size_t kMaxOverrides = 16;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::size_t start = 0;
  while (start <= text.size() && overrides.size() < kMaxOverrides) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    overrides.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  ramp::fuzz::check(ramp::sim::load_scenario_text(kBase, "base.yaml", overrides));
  return 0;
}
