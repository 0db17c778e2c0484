// libFuzzer target: the `--set KEY=VALUE` parser. Each line of the input is one override of a
// valid scenario with obstacles, a script and a bridge block; the result must keep the
// loader's promises (fuzz_inputs.hpp). Build and run: scripts/fuzz.sh.

#include <cstdio>
#include <cstdlib>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ramp::fuzz::run_overrides(std::string(reinterpret_cast<const char*>(data), size), [](const char* what) {
    std::fprintf(stderr, "fuzz: broken promise: %s\n", what);
    std::abort();
  });
  return 0;
}
