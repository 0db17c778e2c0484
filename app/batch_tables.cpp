#include "app/batch_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

namespace ramp::app {

namespace {

constexpr const char* kNone = "—";

std::string num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  if (std::string(buf).find_first_not_of("-0.") == std::string::npos) std::snprintf(buf, sizeof buf, "%.*f", decimals, 0.0);
  return buf;  // no "-0.00"
}

std::string with_unit(const std::string& v, const std::string& unit) { return unit.empty() ? v : v + " " + unit; }

/// Markdown cell text: pipes escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string row(const std::vector<std::string>& cells) {
  std::string r = "|";
  for (const auto& c : cells) r += " " + cell(c) + " |";
  return r + "\n";
}

std::string rule(std::size_t n) {
  std::string r = "|";
  for (std::size_t i = 0; i < n; ++i) r += "---|";
  return r + "\n";
}

std::string mean_cell(const SampleStats& s, int d, const std::string& unit) {
  return s.n ? with_unit(num(s.mean, d), unit) : kNone;
}
std::string sd_cell(const SampleStats& s, int d, const std::string& unit) {
  return s.n ? with_unit(num(s.sd, d), unit) : kNone;
}
std::string ci_cell(const SampleStats& s, int d, const std::string& unit) {
  return s.n >= 2 ? with_unit("[" + num(s.ci_lo, d) + ", " + num(s.ci_hi, d) + "]", unit) : kNone;
}
/// "mean ± sd unit [lo, hi]"
std::string summary_cell(const SampleStats& s, int d, const std::string& unit) {
  if (!s.n) return kNone;
  std::string c = num(s.mean, d) + " ± " + num(s.sd, d);
  c = with_unit(c, unit);
  if (s.n >= 2) c += " [" + num(s.ci_lo, d) + ", " + num(s.ci_hi, d) + "]";
  return c;
}

/// Significant digits for cycle times that may be microseconds or seconds.
std::string time_cell(double v, const std::string& unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return with_unit(buf, unit);
}

const Json* setup_of(const BatchInfo& info, const std::string& scenario) {
  for (const auto& s : info.setups)
    if (s.value("name", "") == scenario) return &s;
  return nullptr;
}

void table_one(std::ostringstream& md, const std::vector<const GroupStats*>& gs, bool paper) {
  md << "### Table I: execution time\n\n";
  md << "Time from start to goal [s], over the runs that reached the goal.\n\n";
  std::vector<std::string> head{""};
  const auto paper_time = [](const std::string& mode, bool sd) -> std::string {
    if (mode == "hybrid") return num(sd ? PaperFigures::hybrid_time_sd : PaperFigures::hybrid_time_mean, 2) + " s";
    if (mode == "holonomic")
      return num(sd ? PaperFigures::holonomic_time_sd : PaperFigures::holonomic_time_mean, 2) + " s";
    return "";
  };
  std::vector<std::string> mean{"mean execution time"}, sd{"standard deviation"}, ci{"95% confidence interval of the mean"},
      n{"runs reaching the goal / runs"};
  for (const GroupStats* g : gs) {
    const SampleStats& t = g->metric("time_to_goal");
    const bool with_paper = paper && !paper_time(g->mode, false).empty();
    head.push_back(g->mode + (g->mode == "hybrid" ? " (RAMP-H)" : g->mode == "holonomic" ? " only" : "") + ", ours");
    mean.push_back(mean_cell(t, 2, "s"));
    sd.push_back(sd_cell(t, 2, "s"));
    ci.push_back(ci_cell(t, 2, "s"));
    n.push_back(std::to_string(g->count("goal")) + " / " + std::to_string(g->runs));
    if (with_paper) {
      head.push_back(g->mode + ", paper");
      mean.push_back(paper_time(g->mode, false));
      sd.push_back(paper_time(g->mode, true));
      ci.push_back(kNone);
      n.push_back(std::to_string(PaperFigures::runs) + " runs");
    }
  }
  md << row(head) << rule(head.size()) << row(mean) << row(sd) << row(ci) << row(n) << "\n";
}

void table_two(std::ostringstream& md, const std::vector<const GroupStats*>& gs, bool paper) {
  md << "### Table II: cycle time and number of cycles\n\n";
  md << "Cycle times pooled over every cycle of the runs that reached the goal; numbers per run over those runs.";
  if (paper) md << " The paper's column is its RAMP-H (hybrid) runs.";
  md << "\n\n";
  std::vector<std::string> head{""}, mean{"mean time"}, sd{"standard deviation"}, per{"mean number per run"},
      per_sd{"standard deviation"}, per_ci{"95% confidence interval of the mean number"};
  // One column per mode for a kind of cycle: pooled time (formatted by `cell`), number per run.
  const auto columns = [&](const char* what, const char* count, CycleMoments GroupStats::*times,
                           const std::function<std::string(double)>& cell) {
    for (const GroupStats* g : gs) {
      const SampleStats& k = g->metric(count);
      const CycleMoments& c = g->*times;
      head.push_back(std::string(what) + ", " + g->mode);
      mean.push_back(c.n > 0 ? cell(c.mean) : kNone);
      sd.push_back(c.n > 0 ? cell(c.sd) : kNone);
      per.push_back(mean_cell(k, 1, ""));
      per_sd.push_back(sd_cell(k, 1, ""));
      per_ci.push_back(ci_cell(k, 1, ""));
    }
  };
  // The paper's column for a kind of cycle.
  const auto paper_column = [&](const char* what, const std::string& m, const std::string& s, const std::string& n,
                                const std::string& n_sd) {
    if (!paper) return;
    head.push_back(std::string(what) + ", paper");
    mean.push_back(m);
    sd.push_back(s);
    per.push_back(n);
    per_sd.push_back(n_sd);
    per_ci.push_back(kNone);
  };
  columns("planning cycle", "planning_cycles", &GroupStats::planning_cycle_ms,
          [](double v) { return time_cell(v, "ms"); });
  paper_column("planning cycle", num(PaperFigures::planning_ms_mean, 0) + " ms",
               num(PaperFigures::planning_ms_sd, 0) + " ms", num(PaperFigures::planning_per_run, 0),
               num(PaperFigures::planning_per_run_sd, 0));
  columns("control cycle", "control_cycles", &GroupStats::control_cycle_s,
          [](double v) { return num(v, 2) + " s"; });
  paper_column("control cycle", num(PaperFigures::control_s_mean, 1) + " s", num(PaperFigures::control_s_sd, 2) + " s",
               num(PaperFigures::control_per_run, 0), num(PaperFigures::control_per_run_sd, 1));
  md << row(head) << rule(head.size()) << row(mean) << row(sd) << row(per) << row(per_sd) << row(per_ci) << "\n";
}

/// "12.0% (12) [6.9, 20.0]": a rate over all runs with its 95% confidence interval (Wilson).
std::string rate_ci_cell(const GroupStats& g, const std::string& outcome) {
  if (!g.runs) return kNone;
  const Proportion p = proportion(g.count(outcome), g.runs);
  return num(100.0 * p.p, 1) + "% (" + std::to_string(p.k) + ") [" + num(100.0 * p.ci_lo, 1) + ", " +
         num(100.0 * p.ci_hi, 1) + "]";
}

void comparison(std::ostringstream& md, const std::vector<const GroupStats*>& gs) {
  md << "### Planners side by side\n\n";
  md << "The same seeds in every mode. Rates over all runs, with 95% confidence intervals (Wilson); the rest over "
        "the runs that reached the goal, as mean ± standard deviation [95% confidence interval of the mean]. "
        "The paired comparison takes the seeds on which both the mode and `"
     << (gs.empty() ? std::string() : gs.front()->mode)
     << "` reached the goal: the mean of the mode's time minus the reference's, with its 95% confidence interval "
        "and the number of such seeds. Planning compute per cycle is over all runs: the median of the runs' "
        "own medians and of their 99th percentiles, and the largest cycle of any run.\n\n";
  std::vector<std::string> head{""};
  for (const GroupStats* g : gs) head.push_back(g->mode);
  md << row(head) << rule(head.size());
  const auto line = [&](const std::string& label, auto f) {
    std::vector<std::string> r{label};
    for (const GroupStats* g : gs) r.push_back(f(*g));
    md << row(r);
  };
  const auto metric_line = [&](const char* key) {
    for (const Metric& m : batch_metrics())
      if (std::string(m.key) == key)
        line(m.label, [&](const GroupStats& g) { return summary_cell(g.metric(key), m.decimals, m.unit); });
  };
  line("runs", [](const GroupStats& g) { return std::to_string(g.runs); });
  line("success rate (goal reached)", [](const GroupStats& g) { return rate_ci_cell(g, "goal"); });
  line("collision rate", [](const GroupStats& g) { return rate_ci_cell(g, "collision"); });
  line("timeout rate", [](const GroupStats& g) { return rate_ci_cell(g, "timeout"); });
  line("planner faults; failed runs (error, hung, crashed)", [](const GroupStats& g) {
    return std::to_string(g.count("fault")) + "; " + std::to_string(g.count("error")) + ", " +
           std::to_string(g.count("hung")) + ", " + std::to_string(g.count("crashed"));
  });
  metric_line("time_to_goal");
  const bool with_oracle = std::any_of(gs.begin(), gs.end(), [](const GroupStats* g) { return g->mode == "oracle"; });
  if (with_oracle) {
    metric_line("time_ratio_to_oracle");
    line("collisions: avoidable (the oracle found a way on that seed); not shown avoidable",
         [](const GroupStats& g) -> std::string {
           if (g.mode == "oracle") return kNone;
           return std::to_string(g.avoidable_collisions) + "; " + std::to_string(g.unshown_collisions);
         });
  }
  if (!gs.empty()) {
    const GroupStats& ref = *gs.front();
    line("time to goal minus " + ref.mode + "'s, paired by seed", [&](const GroupStats& g) -> std::string {
      if (&g == &ref) return "(reference)";
      const SampleStats d = paired_time_difference(ref.goal_times, g.goal_times);
      if (!d.n) return kNone;
      std::string c = (d.mean >= 0 ? "+" : "") + num(d.mean, 2) + " s";
      if (d.n >= 2) c += " [" + num(d.ci_lo, 2) + ", " + num(d.ci_hi, 2) + "]";
      return c + " (" + std::to_string(d.n) + " seeds)";
    });
  }
  for (const char* key : {"path_length", "min_clearance", "imminent_collision_time", "rotations_in_place",
                          "rotations_after_start", "trajectory_switches", "mean_abs_accel", "turn_per_metre",
                          "time_split.driving", "time_split.slowed_for_curves", "time_split.turning_in_place",
                          "time_split.paused", "time_split.standing"})
    metric_line(key);
  line("planning compute per cycle: p50, p99, largest", [](const GroupStats& g) {
    return g.planning_runs ? time_cell(g.planning_p50, "ms") + ", " + time_cell(g.planning_p99, "ms") + ", " +
                                 time_cell(g.planning_max, "ms")
                           : std::string(kNone);
  });
  line("planning-cycle compute time, all cycles of goal runs (mean ± sd)", [](const GroupStats& g) {
    const CycleMoments& c = g.planning_cycle_ms;
    return c.n ? time_cell(c.mean, "") + " ± " + time_cell(c.sd, "ms") : kNone;
  });
  line("control-cycle length, all cycles of goal runs (mean ± sd)", [](const GroupStats& g) {
    const CycleMoments& c = g.control_cycle_s;
    return c.n ? num(c.mean, 2) + " ± " + num(c.sd, 2) + " s" : kNone;
  });
  md << "\n";
}

void failures(std::ostringstream& md, const std::vector<const GroupStats*>& gs) {
  std::size_t failed = 0;
  for (const GroupStats* g : gs)
    for (const auto& [cause, n] : g->causes) failed += n;
  if (failed == 0) return;
  md << "### Failures by cause\n\n";
  md << "Runs that did not reach the goal, by what happened at the robot's first contact (summary.json's "
        "`first_contact` and `failure_cause`): `mispredicted`: following a trajectory the planner judged clear, "
        "the obstacle more than 0.1 m from where its last sensing predicted it; `judged_clear`: the same with the "
        "prediction close (the margins were too small); `known_danger`: following a trajectory the planner knew to "
        "collide; `hit_at_rest`: the robot stood (paused, waiting or at its goal); `hit_turning`: turning in place; "
        "`hit_backing_off`; `wall`: a wall or the world's edge; without a contact, the outcome.\n\n";
  std::vector<std::string> head{"cause"};
  for (const GroupStats* g : gs) head.push_back(g->mode);
  md << row(head) << rule(head.size());
  std::vector<std::string> names;
  for (const GroupStats* g : gs)
    for (const auto& [cause, n] : g->causes)
      if (n > 0 && std::find(names.begin(), names.end(), cause) == names.end()) names.push_back(cause);
  // In the order of the first group's list (sim::failure_causes()), then the rest.
  std::vector<std::string> ordered;
  for (const auto& [cause, n] : gs.front()->causes)
    if (std::find(names.begin(), names.end(), cause) != names.end()) ordered.push_back(cause);
  for (const auto& c : names)
    if (std::find(ordered.begin(), ordered.end(), c) == ordered.end()) ordered.push_back(c);
  for (const std::string& cause : ordered) {
    std::vector<std::string> r{"`" + cause + "`"};
    for (const GroupStats* g : gs) {
      std::size_t n = 0;
      for (const auto& [c, k] : g->causes)
        if (c == cause) n = k;
      r.push_back(std::to_string(n));
    }
    md << row(r);
  }
  md << "\n";
}

}  // namespace

std::string tables_markdown(const BatchInfo& info, const std::vector<GroupStats>& groups) {
  std::ostringstream md;
  md << "# Batch results\n\n";
  const Json& def = info.definition;
  const auto seeds = def.value("seeds", Json::object());
  const unsigned long long seed_count = seeds.value("last", 0ULL) - seeds.value("first", 0ULL) + 1;
  md << "Batch `" << info.id << "`: seeds " << seeds.value("first", 0ULL) << "–" << seeds.value("last", 0ULL)
     << " of each scenario in each mode";
  std::size_t held = 0;
  for (const auto& g : groups) held += g.runs;
  md << ", " << held << " of " << info.runs_in_batch << " runs";
  if (!(info.shards.size() == 1 && info.shards[0] == "1/1")) {
    md << " (shards";
    for (const auto& s : info.shards) md << " " << s;
    md << ")";
  }
  md << ". Overrides: ";
  if (def.value("sets", Json::array()).empty()) md << "none";
  for (const auto& s : def.value("sets", Json::array())) md << "`" << s.get<std::string>() << "` ";
  md << ".\n\n";
  if (held < info.runs_in_batch)
    md << "**Incomplete: " << (info.runs_in_batch - held) << " runs of the batch are not in these results.**\n\n";

  for (const auto& scenario : info.scenarios) {
    std::vector<const GroupStats*> gs;
    for (const auto& g : groups)
      if (g.scenario == scenario) gs.push_back(&g);
    const bool paper = scenario == PaperFigures::scenario;
    md << "## " << scenario << "\n\n";
    if (const Json* s = setup_of(info, scenario)) {
      md << "Duration " << s->value("duration", 0.0) << " s; planning cycles at " << s->value("planning_hz", 0.0)
         << " Hz and sensing at " << s->value("sensing_hz", 0.0) << " Hz of sim time; physics at "
         << s->value("physics_hz", 0.0) << " Hz.";
      if (!paper) md << " The paper reports Tables I and II for its three-obstacle case only.";
      md << "\n\n";
    }
    table_one(md, gs, paper);
    table_two(md, gs, paper);
    comparison(md, gs);
    failures(md, gs);
  }

  md << "## What differs in meaning\n\n"
        "- **Planning-cycle time.** The paper's 44 ± 27 ms is the cycle of its planner, a ROS node on a 2.5 GHz "
        "Intel Core i7 whose planning cycles run back to back. Ours is the in-process compute time of one "
        "planning cycle (a steady clock around `Planner::plan`) on the machine that ran the batch: the cost of "
        "the computation, not a cycle period. It is wall-clock, so it varies from run to run and machine to "
        "machine; nothing else in these tables does.\n"
        "- **Planning cycles per run.** Our runs are deterministic: planning cycles fall every "
        "1/`planner.planning_hz` of sim time, so their number per run is about `planning_hz` x time to goal "
        "and says how long the run was, not how fast the planner is. The paper's number is what its "
        "back-to-back loop achieved in each run.\n"
        "- **Control cycles** are adaptive in both: a cycle ends where the planner sets the next one.\n"
        "- **Runs.** The paper reports 10 runs in Stage with real-time ROS nodes; ours are "
     << seed_count << " seeds of each scenario in each mode in a Box2D world, each bit-for-bit reproducible "
        "from its seed. The obstacles' S-like motion is drawn from the seed, so seeds are different "
        "experiments, not repetitions of one.\n"
        "- **Statistics.** Times and counts are over the runs that reached the goal, as the paper's are over "
        "its runs; rates are over all runs. Confidence intervals use Student's t with n - 1 degrees of "
        "freedom. The paper reports no rates, clearance, pauses, rotations, switches or smoothness.\n";
  return md.str();
}

}  // namespace ramp::app
