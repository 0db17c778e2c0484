#pragma once
// Shapes: a map with exactly one of octagon, circle, box, polygon (body frame, x forward).

#include "sim/scenario/key.hpp"
#include "sim/scenario/scenario.hpp"

namespace ramp::sim::format {

constexpr double kMinSize = 0.01;  ///< smallest radius, box side or polygon edge [m]

template <>
struct OneOf<Shape> {
  static constexpr const char* name = "shape";
  static constexpr const char* what = "a shape: {octagon: R}, {circle: R}, {box: [w, h]} or {polygon: [[x, y], ...]}";
  template <class F>
  static void alternatives(Shape& s, F&& f) {
    f(Key("octagon", "m",
          "regular octagon of circumradius R, vertices at 22.5 + k*45 degrees, so a flat face points forward along +x")
          .positive().at_least(kMinSize),
      Shape::Kind::octagon, s.radius);
    f(Key("circle", "m", "disc of radius R").positive().at_least(kMinSize), Shape::Kind::circle, s.radius);
    f(Key("box", "m", "rectangle centred on the body, w along x, h along y")
          .positive().at_least(kMinSize).as("a box size [w, h]").type("`[w, h]`"),
      Shape::Kind::box, s.box);
    f(Key("polygon", "m",
          "strictly convex (no three in a line), counter-clockwise, consecutive vertices at least 0.01 apart")
          .type("`[[x, y], ...]`"),
      Shape::Kind::polygon, Polygon{s.polygon});
  }
};

}  // namespace ramp::sim::format
