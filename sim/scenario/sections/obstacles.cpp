// Reading obstacles and their scripts: names unique, starts inside the world grown by its
// margin, goto points where the obstacle can reach them, footprints placed at the start.

#include <set>

#include "sim/scenario/block_reader.hpp"
#include "sim/scenario/sections/read_context.hpp"

namespace ramp::sim::format {
namespace {

using yaml::Node;

/// A goto point must be reachable: inside the walled world, or the world grown by its margin.
PointCheck point_check(ReadContext& ctx) {
  return [&ctx](const Field& p, const Vec2& v) {
    if (!ctx.world) return true;
    const Pose at{v.x(), v.y(), 0.0};
    if (ctx.world->walls) return centre_inside(ctx.c, p, at, ctx.world->region, "the walled world");
    return centre_inside(ctx.c, p, at, ctx.world->grown, "the world grown by its margin");
  };
}

bool read_step(ReadContext& ctx, const Field& f, ScriptStep& st) {
  Checker& c = ctx.c;
  const Block& b = block<ScriptStep>();
  const Node& n = *f.node;
  st.mark = Checker::source_mark(n.mark);
  if (n.kind != Node::Kind::map || n.keys.size() != 1) {
    const std::string got = n.kind == Node::Kind::map ? (n.keys.empty() ? std::string("an empty map") : join(n.keys))
                                                       : describe(n);
    c.error(n.mark, f.path + ": a step is a map with one key, one of " + join(b.keys()) + "; got " + got);
    return false;
  }
  if (!c.map(f, b, b.what)) return false;
  const Field v = Checker::get(f, n.keys[0]);
  bool ok = false;  // an unknown step is reported by map()
  OneOf<ScriptStep>::alternatives(st, [&](const Key& k, ScriptStep::Kind kind, auto&& field) {
    using V = std::decay_t<decltype(field)>;
    if (n.keys[0] != k.name) return;
    st.kind = kind;
    if constexpr (has_table<V>::value)
      ok = read_block(c, v, field, false, true, kind == ScriptStep::Kind::go_to ? point_check(ctx) : PointCheck{});
    else
      ok = read_value(c, k, v, field);
  });
  return ok;
}

bool read_script(ReadContext& ctx, const Field& f, std::vector<ScriptStep>& out) {
  if (!f.node || f.node->kind == Node::Kind::null) return true;  // `script:` with nothing: no steps
  if (f.node->kind != Node::Kind::seq) {
    ctx.c.error(Checker::at(f), f.path + ": expected a list of steps, got " + describe(*f.node));
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < f.node->items.size(); ++i) {
    ScriptStep step;
    if (read_step(ctx, Checker::item(f, i), step)) out.push_back(step);
    else ok = false;
  }
  return ok;
}

void read_obstacle(ReadContext& ctx, const Field& f, ObstacleSpec& o, std::set<std::string>& names, Placed& placed) {
  Checker& c = ctx.c;
  const Block& b = block<ObstacleSpec>();
  if (!c.map(f, b, b.what)) return;
  BlockReader r(c, f);
  bool place = false;  // shape and start valid, start inside the world grown by its margin
  Field start;
  r.after("name", [&](const Field& name, bool ok) {
    if (ok && !names.insert(o.name).second)
      c.error(Checker::at(name), name.path + ": duplicate obstacle name " + shown(o.name));
  });
  r.after("start", [&](const Field& s, bool ok) {
    start = s;
    place = r.ok("shape") && ok;
    if (place && ctx.world) place = centre_inside(c, s, o.start, ctx.world->grown, "the world grown by its margin");
  });
  r.custom("script", [&](const Field& script) { return read_script(ctx, script, o.script); });
  r.after("script", [&](const Field& script, bool) {
    if (o.is_static && !o.script.empty()) c.error(script.key_mark, script.path + ": a static obstacle has no script");
  });
  Table<ObstacleSpec>::keys(o, r);
  placed.what = "obstacle " + shown(o.name);
  const bool own_shape = Checker::get(f, "shape").node != nullptr;
  if (place && (ctx.robot_shape_ok || own_shape)) place_body(c, ctx.world, placed, start, o.shape, o.start);
}

}  // namespace

bool read_obstacles(ReadContext& ctx, const Field& f, std::vector<ObstacleSpec>& out) {
  if (!f.node || f.node->kind == Node::Kind::null) return true;  // `obstacles:` with nothing: none
  const Node& n = *f.node;
  if (n.kind != Node::Kind::seq) {
    ctx.c.error(Checker::at(f), "obstacles: expected a list of obstacles, got " + describe(n));
    return false;
  }
  const std::size_t most = root().find("obstacles")->max_items;
  if (n.items.size() > most) {
    ctx.c.error(n.mark, "obstacles: " + std::to_string(n.items.size()) + " obstacles, at most " + std::to_string(most));
    return false;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    const Field o = Checker::item(f, i);
    ObstacleSpec spec;
    spec.shape = ctx.robot_shape;
    spec.limits = ctx.robot_limits;
    spec.mark = Checker::source_mark(o.node->mark);
    Placed placed;
    read_obstacle(ctx, o, spec, names, placed);
    out.push_back(std::move(spec));
    ctx.obstacles.push_back(std::move(placed));
  }
  return true;
}

}  // namespace ramp::sim::format
