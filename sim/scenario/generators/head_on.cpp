// head-on: a walled corridor; obstacles start in its far half and drive at the robot along it.

#include "sim/scenario/generators/families.hpp"

namespace ramp::sim::gen {

struct HeadOnKnobs {
  int obstacles{1};     ///< oncoming obstacles
  double speed{0.3};    ///< their mean speed [m/s]
  double length{8.0};   ///< corridor length [m]
  double width{2.0};    ///< corridor width [m]
  double stagger{3.0};  ///< latest start of an obstacle [s]
};

}  // namespace ramp::sim::gen

namespace ramp::sim::format {

template <>
struct Table<gen::HeadOnKnobs> {
  static constexpr const char* name = "head-on";
  static constexpr const char* what = "the knobs of head-on";
  template <class F>
  static void keys(gen::HeadOnKnobs& k, F&& f) {
    f(Key("obstacles", "", "obstacles coming the other way").between(1, 6), k.obstacles);
    f(Key("speed", "m/s", "their mean speed; each drives at 0.8 to 1.2 times it").between(0.05, 1.0), k.speed);
    f(Key("length", "m", "corridor length, start to goal").between(4.0, 20.0), k.length);
    f(Key("width", "m", "corridor width, between its walls").between(1.0, 4.0), k.width);
    f(Key("stagger", "s", "each obstacle waits a time drawn up to this before it starts").between(0.0, 20.0), k.stagger);
  }
};

}  // namespace ramp::sim::format

namespace ramp::sim::gen {
namespace {

bool draw(const HeadOnKnobs& k, Draft& d, std::string& why) {
  Scenario& s = d.s;
  s.world.size = {k.length, k.width};
  s.world.walls = true;
  s.robot.start = {0.5, k.width / 2, 0.0};
  s.robot.goal = Vec2(k.length - 0.5, k.width / 2);
  s.duration = duration_for(s);
  d.place_robot();
  const double r = s.robot.shape.footprint().radius;
  for (int i = 0; i < k.obstacles; ++i) {
    Pose p;
    bool placed = false;
    for (int t = 0; t < 100 && !placed; ++t) {
      p = {d.draw(k.length / 2, k.length - 1.0), d.draw(r + 0.05, k.width - r - 0.05), snap(kPi + d.draw(-0.1, 0.1, 1e-4), 1e-4)};
      placed = d.fits(s.robot.shape, p, 0.15);
    }
    if (!placed) {
      why = "no room for oncoming obstacle " + std::to_string(i + 1) + " in the corridor's far half";
      return false;
    }
    ObstacleSpec& o = d.add("oncoming", s.robot.shape, p);
    const double v = d.draw(0.8 * k.speed, 1.2 * k.speed);
    o.limits = mover_limits(s, v);
    const double wait = d.draw(0.0, k.stagger, 0.1);
    if (wait > 0.0) o.script.push_back(wait_step(wait));
    o.script.push_back(straight_step(v, std::ceil((k.length + 1.0) / v)));
  }
  return true;
}

}  // namespace

Generated head_on(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label) {
  return generate<HeadOnKnobs>("head-on", seed, sets, label, draw);
}

const format::Block& head_on_knobs() { return format::block<HeadOnKnobs>(); }

}  // namespace ramp::sim::gen
