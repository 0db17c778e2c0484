#pragma once
// Named sets of RAMP-H's settings, chosen by `planner.profile`. The defaults of
// planner_params.hpp are the `tuned` profile; `paper` keeps the paper's (Sec. IV: a
// population of 3, 3 children a planning cycle) and what this project did before tuning (a
// switch onto a trajectory that stops at its first knot, resuming onto any trajectory clear
// within the horizon). Keys set explicitly in a scenario or by --set win over a profile.

#include <string>
#include <utility>
#include <vector>

namespace ramp::planner {

struct Profile {
  const char* name;
  const char* doc;                                     ///< one line
  std::vector<std::pair<const char*, double>> values;  ///< flat keys of for_each_param and their values
};

/// Every profile, the default (`tuned`) first.
inline const std::vector<Profile>& profiles() {
  static const std::vector<Profile> p{
      {"tuned", "the defaults: the search sized to a planning-cycle p99 of at most 1 ms on 2 cores", {}},
      {"paper", "the paper's settings (population 3, 3 children a cycle) as this project first reproduced them",
       {{"population", 3}, {"children_per_cycle", 3}, {"margin_growth", 0.1}, {"knot_stops", 1},
        {"resume_feasible_only", 0}}},
  };
  return p;
}

/// The profile named `name`, or nullptr.
inline const Profile* find_profile(const std::string& name) {
  for (const Profile& p : profiles())
    if (name == p.name) return &p;
  return nullptr;
}

}  // namespace ramp::planner
