#pragma once
// The `sim:` section's table.

#include "sim/scenario/key.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim::format {

template <>
struct Table<SimParams> {
  static constexpr const char* name = "sim";
  static constexpr const char* what = "a map of simulator settings";
  template <class F>
  static void keys(SimParams& s, F&& f) {
    f(Key("physics_hz", "Hz", "fixed physics step rate").between(1.0, 1e5), s.physics_hz);
    f(Key("stop_on_collision", "", "end the run as `collision` at the robot's first contact"), s.stop_on_collision);
  }
};

}  // namespace ramp::sim::format
