#include "app/batch_stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/student_t.hpp"
#include "sim/failure_analysis.hpp"
#include "sim/statistics.hpp"

namespace ramp::app {

SampleStats sample_stats(const std::vector<double>& values) {
  const sim::Moments m = sim::moments(values);
  SampleStats s;
  s.n = m.n;
  s.mean = m.mean;
  s.sd = m.sd;
  s.min = m.min;
  s.p50 = m.p50;
  s.max = m.max;
  s.ci_lo = s.ci_hi = s.mean;
  if (s.n >= 2) {
    const double half = student_t_quantile(0.975, static_cast<double>(s.n - 1)) * s.sd / std::sqrt(double(s.n));
    s.ci_lo = s.mean - half;
    s.ci_hi = s.mean + half;
  }
  return s;
}

Proportion proportion(std::size_t k, std::size_t n) {
  Proportion r;
  r.k = k;
  r.n = n;
  if (n == 0) return r;
  const double z = 1.959963984540054;  // the 97.5% quantile of the standard normal
  const double p = double(k) / double(n), z2n = z * z / double(n);
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / double(n) + z2n / (4.0 * double(n))) / (1.0 + z2n);
  r.p = p;
  r.ci_lo = std::max(0.0, centre - half);
  r.ci_hi = std::min(1.0, centre + half);
  return r;
}

SampleStats paired_time_difference(const std::vector<std::pair<std::uint64_t, double>>& a,
                                   const std::vector<std::pair<std::uint64_t, double>>& b) {
  std::vector<double> d;
  std::size_t j = 0;
  for (const auto& [seed, t] : a) {  // both sorted by seed
    while (j < b.size() && b[j].first < seed) ++j;
    if (j < b.size() && b[j].first == seed) d.push_back(b[j].second - t);
  }
  return sample_stats(d);
}

CycleMoments pool(const std::vector<CycleMoments>& runs) {
  CycleMoments p;
  double sum = 0.0;
  for (const auto& r : runs) {
    if (r.n == 0) continue;
    p.n += r.n;
    sum += r.n * r.mean;
    p.max = p.n == r.n ? r.max : std::max(p.max, r.max);
  }
  if (p.n == 0) return p;
  p.mean = sum / p.n;
  double ss = 0.0;
  for (const auto& r : runs)
    if (r.n > 0) ss += (r.n - 1.0) * r.sd * r.sd + r.n * (r.mean - p.mean) * (r.mean - p.mean);
  p.sd = p.n > 1 ? std::sqrt(ss / (p.n - 1.0)) : 0.0;
  return p;
}

const std::vector<Metric>& batch_metrics() {
  static const std::vector<Metric> m{
      {"time_to_goal", "time to goal", "s", 2},
      {"path_length", "path length", "m", 2},
      {"min_clearance", "minimum clearance", "m", 3},
      {"imminent_collision_time", "time paused for imminent collision", "s", 2},
      {"rotations_in_place", "rotations in place", "", 2},
      {"rotations_after_start", "rotations in place after the start, not paused", "", 2},
      {"time_split.driving", "time driving", "s", 2},
      {"time_split.slowed_for_curves", "time slowed for curves", "s", 2},
      {"time_split.turning_in_place", "time turning in place", "s", 2},
      {"time_split.paused", "time paused (backing off included)", "s", 2},
      {"time_split.standing", "time standing (not paused)", "s", 2},
      {"trajectory_switches", "trajectory switches", "", 2},
      {"mean_abs_accel", "smoothness: mean |dv/dt|", "m/s²", 3},
      {"turn_per_metre", "smoothness: heading change per metre", "rad/m", 3},
      {"planning_cycles", "planning cycles per run", "", 1},
      {"control_cycles", "control cycles per run", "", 2},
      {"sensing_cycles", "sensing cycles per run", "", 1},
      {"max_speed", "largest speed", "m/s", 3},
      {"max_angular_speed", "largest turn rate", "rad/s", 3},
      {"planning_cycle_ms.mean", "mean planning-cycle compute time of a run", "ms", 4},
      {"planning_cycle_ms.p99", "99th percentile planning-cycle compute time of a run", "ms", 4},
      {"wall_time", "wall time of a run", "s", 3},
      {"time_ratio_to_oracle", "time to goal / the oracle's on the same seed", "", 3},
  };
  return m;
}

const std::vector<std::string>& outcome_names() {
  static const std::vector<std::string> o{"goal", "collision", "timeout", "fault", "error", "hung", "crashed"};
  return o;
}

std::size_t GroupStats::count(const std::string& outcome) const {
  for (const auto& [name, n] : outcomes)
    if (name == outcome) return n;
  return 0;
}

double GroupStats::rate(const std::string& outcome) const { return runs ? double(count(outcome)) / runs : 0.0; }

const SampleStats& GroupStats::metric(const std::string& key) const {
  for (const auto& [k, s] : metrics)
    if (k == key) return s;
  throw std::out_of_range("no metric " + key);
}

namespace {

/// A flattened field of a row ("a.b"), null if absent.
const Json& field(const Json& row, const std::string& key) {
  static const Json null;
  const Json* j = &row;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!j->is_object() || !j->contains(part)) return null;
    j = &(*j)[part];
    if (dot == std::string::npos) return *j;
    start = dot + 1;
  }
}

CycleMoments cycle_moments(const Json& row, const std::string& key) {
  const Json& m = field(row, key);
  CycleMoments c;
  if (!m.is_object()) return c;
  const auto num = [&](const char* k) { return m.contains(k) && m[k].is_number() ? m[k].get<double>() : 0.0; };
  c.n = static_cast<std::size_t>(num("n"));
  c.mean = num("mean");
  c.sd = num("sd");
  c.max = m.contains("max") ? num("max") : c.mean;
  return c;
}

}  // namespace

std::vector<GroupStats> group_stats(const BatchInfo& info, const std::vector<RunRecord>& records) {
  std::vector<GroupStats> groups;
  for (std::size_t s = 0; s < info.scenarios.size(); ++s)
    for (std::size_t m = 0; m < info.modes.size(); ++m) {
      GroupStats g;
      g.scenario = info.scenarios[s];
      g.mode = info.modes[m];
      std::vector<const Json*> goal_rows;
      std::vector<std::pair<std::string, std::size_t>> counts;
      for (const auto& o : outcome_names()) counts.emplace_back(o, 0);
      for (const auto& r : records) {
        if (r.scenario != s || r.mode != m) continue;
        ++g.runs;
        const std::string outcome = r.row.value("outcome", std::string("?"));
        auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == outcome; });
        if (it == counts.end()) counts.emplace_back(outcome, 1);
        else ++it->second;
        if (outcome == "goal") goal_rows.push_back(&r.row);
      }
      g.outcomes = std::move(counts);
      for (const Metric& metric : batch_metrics()) {
        std::vector<double> v;
        for (const Json* row : goal_rows) {
          const Json& x = field(*row, metric.key);
          if (x.is_number()) v.push_back(x.get<double>());
        }
        g.metrics.emplace_back(metric.key, sample_stats(v));
      }
      std::vector<CycleMoments> plan, control;
      for (const Json* row : goal_rows) {
        plan.push_back(cycle_moments(*row, "planning_cycle_ms"));
        control.push_back(cycle_moments(*row, "control_cycle_s"));
      }
      g.planning_cycle_ms = pool(plan);
      g.control_cycle_s = pool(control);
      std::vector<double> p50, p99;
      for (const auto& r : records) {
        if (r.scenario != s || r.mode != m) continue;
        if (r.row.value("outcome", std::string()) == "goal" && field(r.row, "time_to_goal").is_number())
          g.goal_times.emplace_back(r.seed, field(r.row, "time_to_goal").get<double>());
        const Json &a = field(r.row, "planning_cycle_ms.p50"), &b = field(r.row, "planning_cycle_ms.p99"),
                   &c = field(r.row, "planning_cycle_ms.max"), &n = field(r.row, "planning_cycle_ms.n");
        if (!(a.is_number() && b.is_number() && c.is_number() && n.is_number() && n.get<double>() > 0)) continue;
        p50.push_back(a.get<double>());
        p99.push_back(b.get<double>());
        g.planning_max = std::max(g.planning_max, c.get<double>());
      }
      std::sort(g.goal_times.begin(), g.goal_times.end());
      for (const std::string& c : sim::failure_causes()) g.causes.emplace_back(c, 0);
      for (const auto& r : records) {
        if (r.scenario != s || r.mode != m || r.row.value("outcome", std::string()) == "goal") continue;
        const Json& c = field(r.row, "failure_cause");
        const std::string cause = c.is_string() ? c.get<std::string>() : r.row.value("outcome", std::string("?"));
        auto it = std::find_if(g.causes.begin(), g.causes.end(), [&](const auto& x) { return x.first == cause; });
        if (it == g.causes.end()) g.causes.emplace_back(cause, 1);
        else ++it->second;
        const Json& avoidable = field(r.row, "collision_avoidable");
        if (avoidable.is_boolean()) ++(avoidable.get<bool>() ? g.avoidable_collisions : g.unshown_collisions);
      }
      g.planning_runs = p50.size();
      g.planning_p50 = sim::moments(p50).p50;
      g.planning_p99 = sim::moments(p99).p50;
      groups.push_back(std::move(g));
    }
  return groups;
}

Json to_json(const GroupStats& g) {
  Json j;
  j["mode"] = g.mode;
  j["runs"] = g.runs;
  j["outcomes"] = Json::object();
  for (const auto& [name, n] : g.outcomes) j["outcomes"][name] = n;
  const std::size_t failed = g.count("error") + g.count("hung") + g.count("crashed");
  j["rates"] = {{"success", g.rate("goal")}, {"collision", g.rate("collision")}, {"timeout", g.rate("timeout")},
                {"failed", g.runs ? double(failed) / g.runs : 0.0}};
  Json ci = Json::object();
  for (const auto& [key, outcome] : {std::pair<const char*, const char*>{"success", "goal"}, {"collision", "collision"},
                                     {"timeout", "timeout"}}) {
    const Proportion p = proportion(g.count(outcome), g.runs);
    ci[key] = {p.ci_lo, p.ci_hi};
  }
  j["rates_ci95"] = std::move(ci);
  if (g.avoidable_collisions + g.unshown_collisions > 0)
    j["collisions_vs_oracle"] = {{"avoidable", g.avoidable_collisions}, {"not_shown_avoidable", g.unshown_collisions}};
  j["failure_causes"] = Json::object();
  for (const auto& [cause, n] : g.causes)
    if (n > 0) j["failure_causes"][cause] = n;
  Json stats = Json::object();
  for (const auto& [key, s] : g.metrics) {
    if (s.n == 0) {
      stats[key] = {{"n", 0}};
      continue;
    }
    stats[key] = {{"n", s.n},         {"mean", s.mean}, {"sd", s.sd}, {"ci95", {s.ci_lo, s.ci_hi}},
                  {"min", s.min},     {"p50", s.p50},   {"max", s.max}};
  }
  j["over_goal_runs"] = std::move(stats);
  j["planning_cycle_ms"] = {{"cycles", g.planning_cycle_ms.n},
                            {"mean", g.planning_cycle_ms.mean},
                            {"sd", g.planning_cycle_ms.sd},
                            {"max", g.planning_cycle_ms.max}};
  j["control_cycle_s"] = {{"cycles", g.control_cycle_s.n}, {"mean", g.control_cycle_s.mean}, {"sd", g.control_cycle_s.sd}};
  j["planning_cycle_ms_all_runs"] = {
      {"runs", g.planning_runs}, {"p50", g.planning_p50}, {"p99", g.planning_p99}, {"max", g.planning_max}};
  return j;
}

}  // namespace ramp::app
