#include "app/oracle_fields.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace ramp::app {

void add_oracle_fields(const BatchInfo& info, std::vector<RunRecord>& records) {
  const auto it = std::find(info.modes.begin(), info.modes.end(), kOracleMode);
  if (it == info.modes.end()) return;
  const std::size_t oracle = static_cast<std::size_t>(it - info.modes.begin());
  std::map<std::pair<std::size_t, std::uint64_t>, const Json*> bound;  // (scenario, seed) -> oracle's row
  for (const RunRecord& r : records)
    if (r.mode == oracle) bound[{r.scenario, r.seed}] = &r.row;
  for (RunRecord& r : records) {
    if (r.mode == oracle) continue;
    for (const char* k : {"oracle_time_to_goal", "time_ratio_to_oracle", "collision_avoidable"}) r.row.erase(k);
    const auto b = bound.find({r.scenario, r.seed});
    if (b == bound.end()) continue;
    const Json& o = *b->second;
    const bool oracle_goal = o.value("outcome", std::string()) == "goal" && o.contains("time_to_goal") &&
                             o["time_to_goal"].is_number() && o["time_to_goal"].get<double>() > 0;
    if (oracle_goal) {
      const double t_oracle = o["time_to_goal"].get<double>();
      r.row["oracle_time_to_goal"] = t_oracle;
      if (r.row.value("outcome", std::string()) == "goal" && r.row.contains("time_to_goal") &&
          r.row["time_to_goal"].is_number())
        r.row["time_ratio_to_oracle"] = r.row["time_to_goal"].get<double>() / t_oracle;
    }
    if (r.row.value("outcome", std::string()) == "collision")
      r.row["collision_avoidable"] = o.value("oracle_status", std::string()) == "found";
  }
}

}  // namespace ramp::app
