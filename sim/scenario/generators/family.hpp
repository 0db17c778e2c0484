#pragma once
// What every family of generated scenes shares. Its knobs are a table like the format's
// (key.hpp: name, unit, range, default, meaning), set by KEY=VALUE as --set sets scenario keys
// and checked the same way. A scene is drawn into a Draft from the one seeded generator
// (planner/rng.hpp) and kept only when its bodies are apart and its start and goal are free
// and joined past the static geometry (reachability.hpp); else it is drawn again.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/rng.hpp"
#include "sim/scenario/block_reader.hpp"
#include "sim/scenario/footprint_geometry.hpp"
#include "sim/scenario/generators/reachability.hpp"
#include "sim/scenario/render.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/scenario_overrides.hpp"
#include "sim/scenario/text_hash.hpp"

namespace ramp::sim::gen {

/// A generated scene, or why there is none (errors as the loader's: a knob's at its KEY=VALUE).
struct Generated {
  std::optional<Scenario> scene;
  std::vector<LoadError> errors;
};

constexpr int kDraws = 50;           ///< scenes drawn for one seed before the generator gives up
constexpr int kPlacements = 20000;   ///< bodies tried in place for one seed, all draws together

/// A scene being drawn: the scenario so far and the bodies placed in it.
class Draft {
 public:
  /// Draws from `rng`; each body tried in place takes one of `budget`.
  Draft(Rng& rng, int& budget) : rng_(rng), budget_(budget) {}

  Scenario s;

  /// Uniform in [lo, hi], rounded to a multiple of `step` (the YAML stays short).
  double draw(double lo, double hi, double step = 1e-3);
  /// Uniform integer in [lo, hi].
  int draw_int(int lo, int hi);
  bool coin() { return rng_.below(2) == 1; }

  /// Keep the robot's start (its footprint) and goal (a disc of its circumradius) as placed.
  void place_robot();
  /// Whether a body there keeps `gap` [m] from every body placed so far (false, too, once the
  /// budget of placements is spent).
  bool fits(const Shape& shape, const Pose& pose, double gap);
  /// A new obstacle "<prefix><k>" (k from 1), placed.
  ObstacleSpec& add(const std::string& prefix, const Shape& shape, const Pose& pose, bool is_static = false);
  /// Draw a pose in [x0, x1] x [y0, y1] (heading in [-pi, pi)) where `shape` keeps `gap`
  /// from everything placed and its centre `clear` from the robot's start and goal; false
  /// after `tries` draws.
  bool find_pose(const Shape& shape, double x0, double x1, double y0, double y1, double gap, double clear, Pose& out,
                 int tries = 200);

 private:
  Rng& rng_;
  int& budget_;
  std::vector<PlacedFootprint> placed_;
  std::vector<double> radii_;  ///< circumradius of each placed body [m]
};

/// `x` rounded to a multiple of `step` (a power of ten below 1), as short a decimal as it reads.
double snap(double x, double step = 1e-3);

// Script steps.
ScriptStep wait_step(double time);
ScriptStep straight_step(double speed, double time);
ScriptStep s_motion_step(std::array<double, 2> speed, std::array<double, 2> rate, std::array<double, 2> leg,
                         double time);
ScriptStep goto_step(std::vector<Vec2> points, double speed);

/// The robot's limits, the speed raised to let an obstacle drive at up to `speed` [m/s].
Limits mover_limits(const Scenario& s, double speed);

/// Time for the robot to reach its goal four times over along the straight line, at least 60 s.
double duration_for(const Scenario& s);

/// The knobs K from "KEY=VALUE" texts, checked against Table<K>; errors name `label` as FILE.
template <class K>
bool read_knobs(const std::vector<std::string>& sets, const std::string& label, const std::string& family, K& out,
                std::vector<LoadError>& errors) {
  format::Checker c("knobs", sets, label);
  try {
    yaml::Node root;
    root.kind = yaml::Node::Kind::map;
    std::vector<yaml::Problem> problems;
    for (const Override& o : parse_overrides(sets, problems))
      apply_override(root, o, problems, format::block<K>(), family + "'s knobs");
    for (const auto& p : problems) c.problem(p);
    format::read_block(c, format::Field{&root, {}, ""}, out, false);
  } catch (const format::TooManyErrors&) {
  }
  errors = std::move(c.errors);
  return errors.empty();
}

/// "k=v" of every knob that differs from its default, in the table's order.
template <class K>
std::vector<std::string> changed_knobs(K knobs) {
  K defaults;
  std::vector<std::string> d, out;
  format::Table<K>::keys(defaults, [&](const format::Key&, auto& f) { d.push_back(format::render(f, format::Style::yaml)); });
  std::size_t i = 0;
  format::Table<K>::keys(knobs, [&](const format::Key& k, auto& f) {
    const std::string v = format::render(f, format::Style::yaml);
    if (v != d[i++]) out.push_back(std::string(k.name) + "=" + v);
  });
  return out;
}

/// Name, seed and description of a finished scene; the robot's start and goal checked free
/// and joined. "" when the scene is good, else why not.
std::string finish(Scenario& s, const std::string& family, std::uint64_t seed, const std::vector<std::string>& knobs);

/// The scene of `seed`: knobs read from `sets`, then scenes drawn by `draw` (which says why
/// it failed, if it does) until one is good, at most kDraws.
template <class K>
Generated generate(const std::string& family, std::uint64_t seed, const std::vector<std::string>& sets,
                   const std::string& label, bool (*draw)(const K&, Draft&, std::string& why)) {
  Generated g;
  K knobs;
  if (!read_knobs(sets, label, family, knobs, g.errors)) return g;
  Rng rng = Rng::stream(seed, fnv1a(family));
  int budget = kPlacements;
  std::string why;
  for (int i = 0; i < kDraws && budget > 0; ++i) {
    Draft d(rng, budget);
    if (!draw(knobs, d, why)) continue;
    why = finish(d.s, family, seed, changed_knobs(knobs));
    if (why.empty()) {
      g.scene = std::move(d.s);
      return g;
    }
  }
  g.errors.push_back({"gen:" + family, 1, 1,
                      family + ": no scene for seed " + std::to_string(seed) + " (" + why + ", " +
                          (budget > 0 ? "in " + std::to_string(kDraws) + " draws" : "after " + std::to_string(kPlacements) + " placements") +
                          "); try other knobs"});
  return g;
}

}  // namespace ramp::sim::gen
