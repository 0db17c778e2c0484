#pragma once
// The `planner:` section's table: the mode, every flat key of planner::for_each_param (RAMP-H's
// and the shared ones), and a block per planner with parameters of its own (`oracle:`, `dwa:`, ...),
// each read through that planner's for_each_param overload. A new block is a Table<> below
// and one row in Table<PlannerParams>; the loader, the docs, --set and the JSON Schema follow.

#include <cstdio>
#include <string>

#include "planner/planner_params.hpp"
#include "planner/profile.hpp"
#include "planner/registry.hpp"
#include "sim/scenario/key.hpp"

namespace ramp::sim::format {

/// Names of a static list's items, each item's name its value (the list outlives the names).
template <class List, class Name>
Names<std::string> names_of(const List& items, Name name) {
  Names<std::string> n;
  for (const auto& item : items) n.emplace_back(name(item), name(item));
  return n;
}

/// Every registered planner's name, also those this build lacks (the docs list them all; the
/// top level refuses an unavailable one after reading the block).
inline const Names<std::string>& planner_modes() {
  static const Names<std::string> names =
      names_of(planner::planner_registry(), [](const planner::PlannerEntry& e) { return e.name.c_str(); });
  return names;
}

/// The names of planner/profile.hpp's profiles.
inline const Names<std::string>& planner_profiles() {
  static const Names<std::string> names =
      names_of(planner::profiles(), [](const planner::Profile& p) { return p.name; });
  return names;
}

/// "`paper`: doc; `tuned`: doc (population 32, ...)": the profile key's meaning.
inline std::string planner_profiles_doc() {
  std::string doc = "named settings of RAMP-H (modes hybrid and holonomic; the other modes ignore it) under the keys given here or by `--set`: ";
  for (const planner::Profile& p : planner::profiles()) {
    doc += std::string(&p == &planner::profiles().front() ? "`" : "; `") + p.name + "`: " + p.doc;
    std::string values;
    for (const auto& [key, value] : p.values) {
      char v[32];
      std::snprintf(v, sizeof v, "%g", value);
      values += (values.empty() ? "" : ", ") + std::string(key) + " " + v;
    }
    if (!values.empty()) doc += " (" + values + ")";
  }
  return doc;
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
struct Table<planner::OmplParams> : ParamBlock<planner::OmplParams> {
  static constexpr const char* name = "ompl";
  static constexpr const char* what = "a map of the ompl planner's settings";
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
    static const std::string profile_doc = planner_profiles_doc();
    f(Key("profile", "", profile_doc.c_str()).called("profile"), Choice<std::string>{p.profile, planner_profiles()});
    planner::for_each_param(p, [&](const planner::ParamInfo& info, auto& field) {
      f(Key(info.key, info.unit, info.doc).between(info.min, info.max), field);
    });
    f(Key("ompl", "", "settings of the `ompl` planner").documented_inline(), p.ompl);
    f(Key("oracle", "", "settings of the `oracle` planner's search").documented_inline(), p.oracle);
    f(Key("dwa", "", "settings of the `dwa` planner (window, rollouts, objective)").documented_inline(), p.dwa);
  }
};

}  // namespace ramp::sim::format
