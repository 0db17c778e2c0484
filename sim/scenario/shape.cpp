#include <cmath>

#include "sim/scenario/scenario.hpp"

namespace ramp::sim {

std::vector<Vec2> Shape::vertices() const {
  std::vector<Vec2> v;
  switch (kind) {
    case Kind::octagon:
      v.reserve(8);
      for (int k = 0; k < 8; ++k) {
        const double a = (22.5 + 45.0 * k) * kPi / 180.0;
        v.emplace_back(radius * std::cos(a), radius * std::sin(a));
      }
      break;
    case Kind::box:
      v = {Vec2(-box[0] / 2, -box[1] / 2), Vec2(box[0] / 2, -box[1] / 2), Vec2(box[0] / 2, box[1] / 2),
           Vec2(-box[0] / 2, box[1] / 2)};
      break;
    case Kind::polygon: v = polygon; break;
    case Kind::circle: break;
  }
  return v;
}

Footprint Shape::footprint() const {
  Footprint f;
  f.circle = kind == Kind::circle;
  f.vertices = vertices();
  if (f.circle) {
    f.radius = radius;
  } else {
    f.radius = 0.0;
    for (const auto& p : f.vertices) f.radius = std::max(f.radius, p.norm());
  }
  return f;
}

}  // namespace ramp::sim
