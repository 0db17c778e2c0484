// Reading a scenario document: the top level's keys in order, each section by its reader,
// then the bodies' overlap at the start.

#include <string>
#include <type_traits>

#include "sim/scenario/block_reader.hpp"
#include "sim/scenario/sections/read_context.hpp"
#include "sim/scenario/sections/top_level.hpp"

namespace ramp::sim::format {

std::optional<Scenario> read_scenario(Checker& c, const yaml::Node& root) {
  Scenario s;
  const Block& b = block<Scenario>();
  const Field top{&root, root.mark, ""};
  if (root.kind != yaml::Node::Kind::map) {
    c.error(root.mark, "the top level must be a map of scenario keys (" + join(b.keys()) + "), got " + describe(root));
    return std::nullopt;
  }
  c.map(top, b, b.what);
  ReadContext ctx{c};
  BlockReader r(c, top);
  r.custom("world", [&](const Field& f) { return read_world(ctx, f, s.world); });
  r.custom("robot", [&](const Field& f) { return read_robot(ctx, f, s.robot); });
  r.custom("obstacles", [&](const Field& f) { return read_obstacles(ctx, f, s.obstacles); });
  r.custom("bridge", [&](const Field&) {
    read_bridge(c, top, s);
    return true;
  });
  r.after("planner", [&](const Field& f, bool ok) {
    // A profile sets its keys unless one is given later: in the file beside a profile in the
    // file, or by a --set after the profile's (a node's source: 0 the file, k the k-th --set).
    const yaml::Node* given = Checker::get(f, "profile").node;
    if (const planner::Profile* profile = ok && given && planner::profile_applies_to(s.planner.mode)
                                              ? planner::find_profile(s.planner.profile)
                                              : nullptr)
      planner::apply_profile(*profile, s.planner, [&](const planner::ParamInfo& info) {
        const yaml::Node* key = Checker::get(f, info.key).node;
        return key && key->mark.source >= given->mark.source;
      });
    const planner::PlannerEntry* e = planner::find_planner(s.planner.mode);
    if (ok && e && !e->make) {
      const Field mode = Checker::get(f, "mode");
      c.error(Checker::at(mode), mode.path + ": " + shown(s.planner.mode) + " is not in this build: " + e->unavailable);
    }
  });
  Table<Scenario>::keys(s, r);
  if (ctx.world) check_start_state(c, ctx.robot, ctx.obstacles);
  if (!c.errors.empty()) return std::nullopt;
  return s;
}

}  // namespace ramp::sim::format
