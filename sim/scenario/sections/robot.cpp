// Reading robot: its start and goal inside the world, its footprint placed at the start.

#include "sim/scenario/block_reader.hpp"
#include "sim/scenario/sections/read_context.hpp"

namespace ramp::sim::format {

bool read_robot(ReadContext& ctx, const Field& f, RobotSpec& r) {
  const Block& b = block<RobotSpec>();
  if (!ctx.c.map(f, b, b.what)) return false;
  ctx.robot.what = "the robot";
  BlockReader br(ctx.c, f);
  bool place = false;  // shape and start valid, start inside the world
  Field start;
  br.after("start", [&](const Field& s, bool ok) {
    start = s;
    place = br.ok("shape") && ok;
    if (place && ctx.world) place = centre_inside(ctx.c, s, r.start, ctx.world->region, "the world");
  });
  br.after("goal", [&](const Field& g, bool ok) {
    if (ok && ctx.world) centre_inside(ctx.c, g, Pose{r.goal.x(), r.goal.y(), 0.0}, ctx.world->region, "the world");
  });
  Table<RobotSpec>::keys(r, br);
  ctx.robot_shape = r.shape;
  ctx.robot_shape_ok = br.ok("shape");
  ctx.robot_limits = r.limits;
  if (place) place_body(ctx.c, ctx.world, ctx.robot, start, r.shape, r.start);
  return br.all_ok();
}

}  // namespace ramp::sim::format
