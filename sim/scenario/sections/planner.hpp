#pragma once
// The `planner:` section's table: the mode and every key of planner::for_each_param.
// A planner's own block of keys would be one more row here: f(Key("dwa", ...), p.dwa) with a
// Table<DwaParams> of its own; the loader, the docs, --set and the JSON Schema follow.

#include <string>

#include "planner/planner_params.hpp"
#include "planner/registry.hpp"
#include "sim/scenario/key.hpp"

namespace ramp::sim::format {

/// Every registered planner's name, also those this build lacks (the docs list them all; the
/// top level refuses an unavailable one after reading the block).
inline const Names<std::string>& planner_modes() {
  static const Names<std::string> names = [] {
    Names<std::string> n;
    for (const planner::PlannerEntry& e : planner::planner_registry()) n.emplace_back(e.name.c_str(), e.name);
    return n;
  }();
  return names;
}

/// "`hybrid`: summary; `holonomic`: ...", the mode key's meaning from the registry.
inline std::string planner_modes_doc() {
  std::string doc;
  for (const planner::PlannerEntry& e : planner::planner_registry())
    doc += (doc.empty() ? "`" : "; `") + e.name + "`: " + e.summary;
  return doc;
}

template <>
struct Table<planner::PlannerParams> {
  static constexpr const char* name = "planner";
  static constexpr const char* what = "a map of planner settings";
  template <class F>
  static void keys(planner::PlannerParams& p, F&& f) {
    static const std::string mode_doc = planner_modes_doc();
    f(Key("mode", "", mode_doc.c_str()).called("mode"), Choice<std::string>{p.mode, planner_modes()});
    planner::for_each_param(p, [&](const planner::ParamInfo& info, auto& field) {
      f(Key(info.key, info.unit, info.doc).between(info.min, info.max), field);
    });
  }
};

}  // namespace ramp::sim::format
