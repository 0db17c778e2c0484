// libFuzzer target: any bytes as a scenario file. The loader must refuse or accept it without
// a crash, a leak, a hang or undefined behaviour, and keep its promises (fuzz_checks.hpp).
// Build and run: scripts/fuzz.sh.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ramp::fuzz::check(ramp::sim::load_scenario_text(text, "fuzz.yaml"));
  return 0;
}
