#pragma once
// The `planner:` section's table: the mode, every flat key of planner::for_each_param (RAMP-H's
// and the shared ones), and a block per planner with parameters of its own (`oracle:`, `dwa:`, ...),
// each read through that planner's for_each_param overload. A new block is a Table<> below
// and one row in Table<PlannerParams>; the loader, the docs, --set and the JSON Schema follow.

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

/// The keys of a planner's block, from its for_each_param(P&, F&&) overload.
template <class P>
struct ParamBlock {
  template <class F>
  static void keys(P& p, F&& f) {
    planner::for_each_param(p, [&](const planner::ParamInfo& info, auto& field) {
      f(Key(info.key, info.unit, info.doc).between(info.min, info.max), field);
    });
  }
};

template <>
struct Table<planner::OracleParams> : ParamBlock<planner::OracleParams> {
  static constexpr const char* name = "oracle";
  static constexpr const char* what = "a map of the oracle's settings";
};

template <>
struct Table<planner::DwaParams> : ParamBlock<planner::DwaParams> {
  static constexpr const char* name = "dwa";
  static constexpr const char* what = "a map of the dynamic window approach's settings";
};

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
    f(Key("oracle", "", "settings of the `oracle` planner's search").documented_inline(), p.oracle);
    f(Key("dwa", "", "settings of the `dwa` planner (window, rollouts, objective)").documented_inline(), p.dwa);
  }
};

}  // namespace ramp::sim::format
