// crowd: a square world, the robot corner to corner, obstacles all around in S-like motion
// (the paper's motion) from poses drawn apart.

#include "sim/scenario/generators/families.hpp"

namespace ramp::sim::gen {

struct CrowdKnobs {
  int obstacles{8};   ///< obstacles in S-like motion
  double speed{0.3};  ///< their top speed [m/s]
  double size{6.0};   ///< side of the square world [m]
  double turn{0.8};   ///< top turn rate of their legs [rad/s]
};

}  // namespace ramp::sim::gen

namespace ramp::sim::format {

template <>
struct Table<gen::CrowdKnobs> {
  static constexpr const char* name = "crowd";
  static constexpr const char* what = "the knobs of crowd";
  template <class F>
  static void keys(gen::CrowdKnobs& k, F&& f) {
    f(Key("obstacles", "", "obstacles in S-like motion").between(1, 40), k.obstacles);
    f(Key("speed", "m/s", "their legs' top speed; each leg's is drawn from 0.85 to 1 times it").between(0.05, 1.0),
      k.speed);
    f(Key("size", "m", "side of the square world; the robot drives corner to corner").between(3.0, 20.0), k.size);
    f(Key("turn", "rad/s", "their legs' top turn rate; each leg's is drawn from 0.6 to 1 times it").between(0.0, 1.5),
      k.turn);
  }
};

}  // namespace ramp::sim::format

namespace ramp::sim::gen {
namespace {

bool draw(const CrowdKnobs& k, Draft& d, std::string& why) {
  Scenario& s = d.s;
  s.world.size = {k.size, k.size};
  s.robot.start = {0.5, 0.5, snap(kPi / 4, 1e-6)};
  s.robot.goal = Vec2(k.size - 0.5, k.size - 0.5);
  s.duration = duration_for(s);
  d.place_robot();
  for (int i = 0; i < k.obstacles; ++i) {
    Pose p;
    if (!d.find_pose(s.robot.shape, 0.3, k.size - 0.3, 0.3, k.size - 0.3, 0.15, 1.0, p)) {
      why = "no room for obstacle " + std::to_string(i + 1) + " of " + std::to_string(k.obstacles);
      return false;
    }
    ObstacleSpec& o = d.add("walker", s.robot.shape, p);
    o.limits = mover_limits(s, k.speed);
    const double wait = d.draw(0.0, 3.0, 0.1);
    if (wait > 0.0) o.script.push_back(wait_step(wait));
    o.script.push_back(s_motion_step({snap(0.85 * k.speed), k.speed},
                                     {snap(0.6 * k.turn), k.turn}, {2.0, 3.0}, s.duration));
  }
  return true;
}

}  // namespace

Generated crowd(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label) {
  return generate<CrowdKnobs>("crowd", seed, sets, label, draw);
}

const format::Block& crowd_knobs() { return format::block<CrowdKnobs>(); }

}  // namespace ramp::sim::gen
