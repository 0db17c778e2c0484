// libFuzzer target: any bytes as a scenario file. The loader must refuse or accept it without
// a crash, a leak, a hang or undefined behaviour, and keep its promises (fuzz_inputs.hpp).
// Build and run: scripts/fuzz.sh.

#include <cstdio>
#include <cstdlib>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ramp::fuzz::run_loader(std::string(reinterpret_cast<const char*>(data), size), [](const char* what) {
    std::fprintf(stderr, "fuzz: broken promise: %s\n", what);
    std::abort();
  });
  return 0;
}
