// crossing: obstacles cross the robot's straight path at right angles, from either side, each
// after its own wait, at about the same speed.

#include "sim/scenario/generators/families.hpp"

namespace ramp::sim::gen {

struct CrossingKnobs {
  int obstacles{3};     ///< crossers
  double speed{0.3};    ///< their mean speed [m/s]
  double length{8.0};   ///< world along the robot's path [m]
  double width{5.0};    ///< world across it, the crossers' run [m]
  double stagger{6.0};  ///< latest start of a crosser [s]
};

}  // namespace ramp::sim::gen

namespace ramp::sim::format {

template <>
struct Table<gen::CrossingKnobs> {
  static constexpr const char* name = "crossing";
  static constexpr const char* what = "the knobs of crossing";
  template <class F>
  static void keys(gen::CrossingKnobs& k, F&& f) {
    f(Key("obstacles", "", "obstacles crossing the robot's path").between(1, 12), k.obstacles);
    f(Key("speed", "m/s", "their mean speed; each drives at 0.8 to 1.2 times it").between(0.05, 1.0), k.speed);
    f(Key("length", "m", "world along the robot's path, start to goal").between(4.0, 20.0), k.length);
    f(Key("width", "m", "world across the path: the crossers' run").between(3.0, 12.0), k.width);
    f(Key("stagger", "s", "each crosser waits a time drawn up to this before it starts").between(0.0, 30.0), k.stagger);
  }
};

}  // namespace ramp::sim::format

namespace ramp::sim::gen {
namespace {

bool draw(const CrossingKnobs& k, Draft& d, std::string& why) {
  Scenario& s = d.s;
  s.world.size = {k.length, k.width};
  s.robot.start = {0.5, k.width / 2, 0.0};
  s.robot.goal = Vec2(k.length - 0.5, k.width / 2);
  s.duration = duration_for(s);
  d.place_robot();
  for (int i = 0; i < k.obstacles; ++i) {
    const bool below = d.coin();
    Pose p;
    bool placed = false;
    for (int t = 0; t < 100 && !placed; ++t) {
      p = {d.draw(1.5, k.length - 1.5), below ? 0.3 : k.width - 0.3, snap((below ? 1 : -1) * kPi / 2 + d.draw(-0.15, 0.15, 1e-4), 1e-4)};
      placed = d.fits(s.robot.shape, p, 0.1);
    }
    if (!placed) {
      why = "no room for crosser " + std::to_string(i + 1);
      return false;
    }
    ObstacleSpec& o = d.add("crosser", s.robot.shape, p);
    const double v = d.draw(0.8 * k.speed, 1.2 * k.speed);
    o.limits = mover_limits(s, v);
    const double wait = d.draw(0.0, k.stagger, 0.1);
    if (wait > 0.0) o.script.push_back(wait_step(wait));
    o.script.push_back(straight_step(v, std::ceil((k.width + 2.0) / v)));
  }
  return true;
}

}  // namespace

Generated crossing(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label) {
  return generate<CrossingKnobs>("crossing", seed, sets, label, draw);
}

const format::Block& crossing_knobs() { return format::block<CrossingKnobs>(); }

}  // namespace ramp::sim::gen
