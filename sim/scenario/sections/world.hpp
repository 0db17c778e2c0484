#pragma once
// The `world:` section's table.

#include "sim/scenario/key.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim::format {

template <>
struct Table<WorldSpec> {
  static constexpr const char* name = "world";
  static constexpr const char* what = "a map with size, walls, margin";
  template <class F>
  static void keys(WorldSpec& w, F&& f) {
    f(Key("size", "m", "the planning region `[0,w] x [0,h]`; knot configurations are drawn inside it")
          .required().positive().as("a size [w, h]").type("`[w, h]`"),
      w.size);
    f(Key("walls", "", "solid walls along the region's border, outside it"), w.walls);
    f(Key("margin", "m", "free space around the region in which bodies may still move").non_negative(), w.margin);
  }
};

}  // namespace ramp::sim::format
