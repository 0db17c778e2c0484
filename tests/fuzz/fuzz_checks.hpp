#pragma once
// What every load must give, whatever its input: a scenario exactly when there is no error,
// at most 50 errors, each at a real position with a message. A violation aborts the fuzzer.

#include <cstdio>
#include <cstdlib>

#include "sim/scenario/scenario_loader.hpp"

namespace ramp::fuzz {

inline void check(const sim::LoadResult& r) {
  const auto fail = [](const char* what) {
    std::fprintf(stderr, "fuzz: broken invariant: %s\n", what);
    std::abort();
  };
  if (r.scenario.has_value() != r.errors.empty()) fail("a scenario exactly when there is no error");
  if (r.errors.size() > 50) fail("at most 50 errors");
  for (const auto& e : r.errors) {
    if (e.line < 1 || e.column < 1) fail("errors at LINE >= 1, COLUMN >= 1");
    if (e.message.empty() || e.file.empty()) fail("errors name a file and say something");
  }
}

}  // namespace ramp::fuzz
