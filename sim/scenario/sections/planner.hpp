#pragma once
// The `planner:` section's table: the mode and every key of planner::for_each_param.
// A planner's own block of keys would be one more row here: f(Key("dwa", ...), p.dwa) with a
// Table<DwaParams> of its own; the loader, the docs, --set and the JSON Schema follow.

#include "planner/planner_params.hpp"
#include "sim/scenario/key.hpp"

namespace ramp::sim::format {

inline const Names<planner::Mode> kModes{
    {"hybrid", planner::Mode::hybrid}, {"holonomic", planner::Mode::holonomic}, {"direct", planner::Mode::direct}};

template <>
struct Table<planner::PlannerParams> {
  static constexpr const char* name = "planner";
  static constexpr const char* what = "a map of planner settings";
  template <class F>
  static void keys(planner::PlannerParams& p, F&& f) {
    f(Key("mode", "",
          "`hybrid`: RAMP-H (Bezier + straight-line hybrid trajectories); `holonomic`: straight segments with "
          "stop-and-rotate at knots (the paper's Table I baseline); `direct`: drive straight at the goal, no "
          "avoidance (a reference, not a planner)")
          .called("mode"),
      Choice<planner::Mode>{p.mode, kModes});
    planner::for_each_param(p, [&](const planner::ParamInfo& info, auto& field) {
      f(Key(info.key, info.unit, info.doc).between(info.min, info.max), field);
    });
  }
};

}  // namespace ramp::sim::format
