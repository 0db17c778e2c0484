// doorway: a walled world cut in two by a wall with one door; the robot goes from one side to
// the other, movers come through the door from the far side.

#include "sim/scenario/generators/families.hpp"

namespace ramp::sim::gen {

struct DoorwayKnobs {
  double door{1.0};    ///< door width [m]
  int movers{2};       ///< obstacles coming through the door
  double speed{0.3};   ///< their speed [m/s]
  double length{8.0};  ///< world across the wall [m]
  double width{6.0};   ///< world along the wall [m]
};

constexpr double kWallThickness = 0.2;  ///< [m]

}  // namespace ramp::sim::gen

namespace ramp::sim::format {

template <>
struct Table<gen::DoorwayKnobs> {
  static constexpr const char* name = "doorway";
  static constexpr const char* what = "the knobs of doorway";
  template <class F>
  static void keys(gen::DoorwayKnobs& k, F&& f) {
    f(Key("door", "m", "width of the door in the wall").between(0.5, 3.0), k.door);
    f(Key("movers", "", "obstacles coming through the door from the goal's side").between(0, 8), k.movers);
    f(Key("speed", "m/s", "their speed").between(0.05, 1.0), k.speed);
    f(Key("length", "m", "world across the wall, which stands in its middle").between(4.0, 16.0), k.length);
    f(Key("width", "m", "world along the wall; at least the door and 0.6 m").between(3.0, 12.0), k.width);
  }
};

}  // namespace ramp::sim::format

namespace ramp::sim::gen {
namespace {

bool draw(const DoorwayKnobs& k, Draft& d, std::string& why) {
  if (k.door + 0.6 > k.width) {
    why = "a door of " + format::num(k.door) + " m does not fit a wall of " + format::num(k.width) + " m";
    return false;
  }
  Scenario& s = d.s;
  s.world.size = {k.length, k.width};
  s.world.walls = true;
  s.robot.start = {0.6, d.draw(0.5, k.width - 0.5), 0.0};
  s.robot.goal = Vec2(k.length - 0.6, d.draw(0.5, k.width - 0.5));
  s.duration = duration_for(s) + std::ceil(2.0 * k.width / s.robot.limits.v);
  d.place_robot();

  const double mid = k.length / 2, door = d.draw(k.door / 2 + 0.3, k.width - k.door / 2 - 0.3);
  const double lo = door - k.door / 2, hi = door + k.door / 2;
  // The wall's two parts, 5 mm short of the world's walls so that rounding keeps them inside.
  for (const auto& [y0, y1] : {std::pair{0.005, lo}, std::pair{hi, k.width - 0.005}}) {
    Shape wall;
    wall.kind = Shape::Kind::box;
    wall.box = {kWallThickness, snap(y1 - y0)};
    d.add("wall", wall, Pose{mid, snap((y0 + y1) / 2), 0.0}, true);
  }

  for (int i = 0; i < k.movers; ++i) {
    Pose p;
    if (!d.find_pose(s.robot.shape, mid + 0.8, k.length - 0.4, 0.4, k.width - 0.4, 0.25, 1.0, p)) {
      why = "no room for mover " + std::to_string(i + 1) + " of " + std::to_string(k.movers) + " beyond the wall";
      return false;
    }
    ObstacleSpec& o = d.add("mover", s.robot.shape, p);
    o.limits = mover_limits(s, k.speed);
    const double wait = d.draw(0.0, 5.0, 0.1);
    if (wait > 0.0) o.script.push_back(wait_step(wait));
    o.script.push_back(goto_step({Vec2(mid + 0.6, door), Vec2(mid - 0.6, door),
                                  Vec2(d.draw(0.6, mid - 1.0), d.draw(0.5, k.width - 0.5))},
                                 k.speed));
  }
  return true;
}

}  // namespace

Generated doorway(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label) {
  return generate<DoorwayKnobs>("doorway", seed, sets, label, draw);
}

const format::Block& doorway_knobs() { return format::block<DoorwayKnobs>(); }

}  // namespace ramp::sim::gen
