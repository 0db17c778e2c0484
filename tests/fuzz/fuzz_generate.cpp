// libFuzzer target: the scene generators with fuzzed seeds and knobs (set like --set): a scene
// that loads, or errors that say why there is none, in bounded time (fuzz_inputs.hpp).
// Build and run: scripts/fuzz.sh.

#include <cstdio>
#include <cstdlib>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ramp::fuzz::run_generate(std::string(reinterpret_cast<const char*>(data), size), [](const char* what) {
    std::fprintf(stderr, "fuzz: broken promise: %s\n", what);
    std::abort();
  });
  return 0;
}
