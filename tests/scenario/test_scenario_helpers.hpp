#pragma once
// Helpers of the scenario loader tests.

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/scenario/scenario_loader.hpp"

namespace ramp::sim::test {

/// Lines 1-3 of most test texts: a minimal valid scenario in a 4 x 4 world.
inline const std::string kMinimal =
    "name: t\n"
    "world: {size: [4, 4]}\n"
    "robot: {start: [1, 1, 0], goal: [3, 3]}\n";

inline LoadResult load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_scenario_text(text, "t.yaml", overrides);
}

inline std::string all_errors(const LoadResult& r) {
  std::string s;
  for (const auto& e : r.errors) s += e.str() + "\n";
  return s;
}

/// The one error of loading `text`, which must fail with exactly one error.
inline LoadError only_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const LoadResult r = load(text, overrides);
  INFO(all_errors(r));
  REQUIRE_FALSE(r.scenario.has_value());
  REQUIRE(r.errors.size() == 1);
  return r.errors[0];
}

/// A scenario that must load.
inline Scenario loads(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const LoadResult r = load(text, overrides);
  INFO(all_errors(r));
  REQUIRE(r.errors.empty());
  REQUIRE(r.scenario.has_value());
  return *r.scenario;
}

/// Check one error's position and that its message contains `part`.
#define CHECK_ERROR(err, file_, line_, column_, part)             \
  do {                                                            \
    const ::ramp::sim::LoadError e_ = (err);                      \
    INFO(e_.str());                                               \
    CHECK(e_.file == (file_));                                    \
    CHECK(e_.line == (line_));                                    \
    CHECK(e_.column == (column_));                                \
    CHECK(e_.message.find(part) != std::string::npos);            \
  } while (0)

}  // namespace ramp::sim::test
