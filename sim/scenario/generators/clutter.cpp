// clutter: a square world strewn with static boxes, discs and convex polygons, and obstacles
// moving among them, S-like or driving rounds through drawn points.

#include <cmath>

#include "sim/scenario/generators/families.hpp"

namespace ramp::sim::gen {

struct ClutterKnobs {
  int statics{8};     ///< static obstacles
  int movers{3};      ///< moving obstacles
  double speed{0.25};  ///< the movers' top speed [m/s]
  double size{7.0};   ///< side of the square world [m]
};

}  // namespace ramp::sim::gen

namespace ramp::sim::format {

template <>
struct Table<gen::ClutterKnobs> {
  static constexpr const char* name = "clutter";
  static constexpr const char* what = "the knobs of clutter";
  template <class F>
  static void keys(gen::ClutterKnobs& k, F&& f) {
    f(Key("statics", "", "static obstacles: boxes, discs and convex polygons of 0.2 to 0.8 m").between(0, 30),
      k.statics);
    f(Key("movers", "", "moving obstacles among them").between(0, 20), k.movers);
    f(Key("speed", "m/s", "the movers' top speed").between(0.05, 1.0), k.speed);
    f(Key("size", "m", "side of the square world; the robot drives corner to corner").between(4.0, 20.0), k.size);
  }
};

}  // namespace ramp::sim::format

namespace ramp::sim::gen {
namespace {

Shape clutter_shape(Draft& d) {
  Shape sh;
  switch (d.draw_int(0, 2)) {
    case 0:
      sh.kind = Shape::Kind::box;
      sh.box = {d.draw(0.2, 0.8), d.draw(0.2, 0.8)};
      break;
    case 1:
      sh.kind = Shape::Kind::circle;
      sh.radius = d.draw(0.1, 0.35);
      break;
    default: {
      // Vertices on a circle, counter-clockwise, each within 30 % of its share of the turn.
      sh.kind = Shape::Kind::polygon;
      const int n = d.draw_int(3, 6);
      const double r = d.draw(0.15, 0.4), share = 2.0 * kPi / n;
      for (int i = 0; i < n; ++i) {
        const double a = i * share + d.draw(-0.3, 0.3, 1e-4) * share;
        sh.polygon.emplace_back(snap(r * std::cos(a)), snap(r * std::sin(a)));
      }
    }
  }
  return sh;
}

bool draw(const ClutterKnobs& k, Draft& d, std::string& why) {
  Scenario& s = d.s;
  s.world.size = {k.size, k.size};
  s.robot.start = {0.5, 0.5, snap(kPi / 4, 1e-6)};
  s.robot.goal = Vec2(k.size - 0.5, k.size - 0.5);
  s.duration = duration_for(s);
  d.place_robot();
  for (int i = 0; i < k.statics; ++i) {
    const Shape sh = clutter_shape(d);
    Pose p;
    if (!d.find_pose(sh, 0.4, k.size - 0.4, 0.4, k.size - 0.4, 0.1, 1.0, p)) {
      why = "no room for static obstacle " + std::to_string(i + 1) + " of " + std::to_string(k.statics);
      return false;
    }
    d.add("pillar", sh, p, true);
  }
  if (const std::string blocked = reach(s).why(); !blocked.empty()) {  // before placing movers
    why = blocked;
    return false;
  }
  for (int i = 0; i < k.movers; ++i) {
    Pose p;
    if (!d.find_pose(s.robot.shape, 0.3, k.size - 0.3, 0.3, k.size - 0.3, 0.25, 1.0, p)) {
      why = "no room for mover " + std::to_string(i + 1) + " of " + std::to_string(k.movers);
      return false;
    }
    ObstacleSpec& o = d.add("mover", s.robot.shape, p);
    o.limits = mover_limits(s, k.speed);
    if (d.coin()) {
      o.script.push_back(s_motion_step({snap(0.7 * k.speed), k.speed}, {0.4, 0.8}, {2.0, 3.0},
                                       s.duration));
    } else {
      std::vector<Vec2> points;
      for (int n = d.draw_int(2, 4); n > 0; --n) points.emplace_back(d.draw(0.3, k.size - 0.3), d.draw(0.3, k.size - 0.3));
      o.script.push_back(goto_step(points, k.speed));
      o.repeat = true;
    }
  }
  return true;
}

}  // namespace

Generated clutter(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label) {
  return generate<ClutterKnobs>("clutter", seed, sets, label, draw);
}

const format::Block& clutter_knobs() { return format::block<ClutterKnobs>(); }

}  // namespace ramp::sim::gen
