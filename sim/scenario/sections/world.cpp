// Reading world: the regions the other sections check bodies against.

#include "sim/scenario/block_reader.hpp"
#include "sim/scenario/sections/read_context.hpp"

namespace ramp::sim::format {

bool read_world(ReadContext& ctx, const Field& f, WorldSpec& w) {
  const Block& b = block<WorldSpec>();
  if (!ctx.c.map(f, b, b.what)) return false;
  BlockReader r(ctx.c, f);
  Table<WorldSpec>::keys(w, r);
  // A bad `walls` still leaves a world to check bodies against.
  if (!r.ok("size") || !r.ok("margin")) return false;
  ctx.world = WorldRegions{w.walls,
                           {0.0, 0.0, w.size[0], w.size[1]},
                           {-w.margin, -w.margin, w.size[0] + w.margin, w.size[1] + w.margin}};
  return true;
}

}  // namespace ramp::sim::format
