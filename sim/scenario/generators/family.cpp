#include "sim/scenario/generators/family.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::sim::gen {

namespace {
constexpr double kElongated = 2.0;  ///< a static box longer than this many times its width is long
}  // namespace

double snap(double x, double step) {
  const double per_unit = std::round(1.0 / step);
  return std::round(x * per_unit) / per_unit;
}

double Draft::draw(double lo, double hi, double step) {
  return std::clamp(snap(rng_.uniform(lo, hi), step), lo, hi);  // rounding may step just outside
}

int Draft::draw_int(int lo, int hi) { return lo + static_cast<int>(rng_.below(static_cast<std::uint32_t>(hi - lo + 1))); }

void Draft::place_robot() {
  const double r = s.robot.shape.footprint().radius;
  placed_.push_back(place(s.robot.shape, s.robot.start));
  radii_.push_back(r);
  Shape goal;
  goal.kind = Shape::Kind::circle;
  goal.radius = r;
  placed_.push_back(place(goal, Pose{s.robot.goal.x(), s.robot.goal.y(), 0.0}));
  radii_.push_back(r);
}

bool Draft::fits(const Shape& shape, const Pose& pose, double gap) {
  if (budget_ <= 0) return false;
  --budget_;
  const PlacedFootprint f = place(shape, pose);
  const double r = shape.footprint().radius;
  for (std::size_t i = 0; i < placed_.size(); ++i)
    if ((placed_[i].centre - f.centre).norm() < r + radii_[i] + gap && separation(f, placed_[i]) < gap) return false;
  return true;
}

ObstacleSpec& Draft::add(const std::string& prefix, const Shape& shape, const Pose& pose, bool is_static) {
  ObstacleSpec o;
  int n = 1;
  for (const ObstacleSpec& other : s.obstacles)
    if (other.name.rfind(prefix, 0) == 0) ++n;
  o.name = prefix + std::to_string(n);
  o.shape = shape;
  o.start = pose;
  o.is_static = is_static;
  o.limits = s.robot.limits;
  placed_.push_back(place(shape, pose));
  radii_.push_back(shape.footprint().radius);
  s.obstacles.push_back(std::move(o));
  return s.obstacles.back();
}

bool Draft::find_pose(const Shape& shape, double x0, double x1, double y0, double y1, double gap, double clear,
                      Pose& out, int tries) {
  const Vec2 start(s.robot.start.x, s.robot.start.y);
  for (int i = 0; i < tries; ++i) {
    const Pose p{draw(x0, x1), draw(y0, y1), draw(-kPi, kPi, 1e-4)};
    const Vec2 c(p.x, p.y);
    if ((c - start).norm() >= clear && (c - s.robot.goal).norm() >= clear && fits(shape, p, gap)) {
      out = p;
      return true;
    }
  }
  return false;
}

ScriptStep wait_step(double time) {
  ScriptStep st;
  st.kind = ScriptStep::Kind::wait;
  st.time = time;
  return st;
}

ScriptStep straight_step(double speed, double time) {
  ScriptStep st;
  st.kind = ScriptStep::Kind::straight;
  st.speed = speed;
  st.time = time;
  return st;
}

ScriptStep s_motion_step(std::array<double, 2> speed, std::array<double, 2> rate, std::array<double, 2> leg,
                         double time) {
  ScriptStep st;
  st.kind = ScriptStep::Kind::s_motion;
  st.speed_range = speed;
  st.rate_range = rate;
  st.switch_range = leg;
  st.time = time;
  return st;
}

ScriptStep goto_step(std::vector<Vec2> points, double speed) {
  ScriptStep st;
  st.kind = ScriptStep::Kind::go_to;
  st.points = std::move(points);
  st.speed = speed;
  return st;
}

Limits mover_limits(const Scenario& s, double speed) {
  Limits l = s.robot.limits;
  l.v = std::max(l.v, snap(speed * 1.25, 0.01));
  return l;
}

double duration_for(const Scenario& s) {
  const double d = (Vec2(s.robot.start.x, s.robot.start.y) - s.robot.goal).norm();
  return std::max(60.0, std::ceil(4.0 * d / s.robot.limits.v));
}

std::string finish(Scenario& s, const std::string& family, std::uint64_t seed, const std::vector<std::string>& knobs) {
  // A long static box (a rack, a wall) as a circle of its circumradius closes the passages
  // beside it: the planners check exact footprints in such a scene.
  for (const ObstacleSpec& o : s.obstacles)
    if (o.is_static && o.shape.kind == Shape::Kind::box &&
        std::max(o.shape.box[0], o.shape.box[1]) > kElongated * std::min(o.shape.box[0], o.shape.box[1]))
      s.planner.collision.exact_footprints = true;
  std::string set;
  for (const auto& k : knobs) set += (set.empty() ? "" : " ") + std::string("--set ") + k;
  s.seed = seed;
  s.name = "gen-" + family + (knobs.empty() ? "" : "-" + fnv1a_hex(set).substr(0, 8));
  s.description = "generated: ramp generate " + family + " --seed " + std::to_string(seed) + (set.empty() ? "" : " " + set);
  return reach(s).why();
}

}  // namespace ramp::sim::gen
