#pragma once
// Named sets of RAMP-H's settings, chosen by `planner.profile`; they apply in the RAMP-H modes
// (hybrid, holonomic) and set nothing in the others, whose tuning stays theirs (DWA reads
// margin_growth too). The defaults of planner_params.hpp are the `paper` profile: the paper's
// Sec. IV population of 3, 3 children a planning cycle (SCENARIO_FORMAT.md's defaults, which a
// scenario file keeps meaning); `tuned` spends the compute the planning cycle leaves. A profile
// sets its keys unless a key is given later than the profile (in the file beside a profile in
// the file, or by a --set after the profile's --set).

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "planner/planner_params.hpp"

namespace ramp::planner {

struct Profile {
  const char* name;
  const char* doc;                                     ///< one line
  std::vector<std::pair<const char*, double>> values;  ///< flat keys of for_each_param and their values
};

/// Every profile, the default (`paper`) first.
inline const std::vector<Profile>& profiles() {
  static const std::vector<Profile> p{
      {"paper", "the defaults: the paper's population of 3 and 3 children a planning cycle", {}},
      {"tuned", "the search sized to the planning cycle's compute (p99 under 1 ms on 2 cores; a population of 64 passes it), obstacles predicted straight ahead and inside the world's edges, arcs of the turning radius instead of turns in place, the executing trajectory always a candidate, turn-rate jumps where pieces meet kept small enough to track",
       {{"population", 48},
        {"children_per_cycle", 60},
        {"margin_growth", 0.05},
        {"heading_weight", 0.05},
        {"prediction_w_eps", 100},
        {"prediction_edges", 1},
        {"clearance_weight", 0.2},
        {"curve_every_knot", 1},
        {"escape_arcs", 1},
        {"skip_tight_knots", 1},
        {"arc_turns", 1},
        {"track_keep_radius", 1},
        {"keep_executing", 1},
        {"turn_when_stuck", 1},
        {"joint_dw", 0.4}}},
  };
  return p;
}

/// Whether a profile sets anything in planner mode `mode`: RAMP-H's modes only.
inline bool profile_applies_to(const std::string& mode) { return mode == "hybrid" || mode == "holonomic"; }

/// The profile named `name`, or nullptr.
inline const Profile* find_profile(const std::string& name) {
  for (const Profile& p : profiles())
    if (name == p.name) return &p;
  return nullptr;
}

/// Set profile `profile`'s keys in `params` (a PlannerParams), but not those for which
/// keep(info) is true (a key given later than the profile).
template <class P, class Keep>
void apply_profile(const Profile& profile, P& params, Keep&& keep) {
  for_each_param(params, [&](const ParamInfo& info, auto& field) {
    if (keep(info)) return;
    for (const auto& [key, value] : profile.values)
      if (std::string(key) == info.key) field = static_cast<std::decay_t<decltype(field)>>(value);
  });
}

}  // namespace ramp::planner
