#include "app/batch_results.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "app/batch_spec.hpp"
#include "app/batch_stats.hpp"
#include "app/batch_tables.hpp"
#include "app/oracle_fields.hpp"
#include "app/output.hpp"
#include "sim/run_summary.hpp"

namespace fs = std::filesystem;

namespace ramp::app {

namespace {

Json footprint_json(const Footprint& f) {
  Json v = Json::array();
  for (const auto& p : f.vertices) v.push_back({p.x(), p.y()});
  return {{"vertices", std::move(v)}, {"radius", f.radius}, {"circle", f.circle}};
}

Json pose_json(const Pose& p) { return {p.x, p.y, p.theta}; }

std::string csv_cell(const Json& v) {
  if (v.is_null()) return "";
  if (!v.is_string()) return v.dump();
  const std::string s = v.get<std::string>();
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string read_file(const fs::path& p, bool& ok) {
  std::ifstream in(p, std::ios::binary);
  ok = static_cast<bool>(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Each non-empty line of a JSON-lines file, parsed; throws on a bad line naming it.
std::vector<Json> read_jsonl(const fs::path& p) {
  bool ok = false;
  const std::string text = read_file(p, ok);
  if (!ok) throw std::runtime_error(p.string() + ": cannot read");
  std::vector<Json> out;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.push_back(Json::parse(line));
    } catch (const std::exception& e) {
      throw std::runtime_error(p.string() + ":" + std::to_string(n) + ": " + e.what());
    }
  }
  return out;
}

std::string describe(const BatchInfo& b) {
  std::string s = "batch " + b.id + " (scenarios";
  for (const auto& n : b.scenarios) s += " " + n;
  s += "; modes";
  for (const auto& m : b.modes) s += " " + m;
  const Json seeds = b.definition.value("seeds", Json::object());
  s += "; seeds " + std::to_string(seeds.value("first", 0ULL)) + "-" + std::to_string(seeds.value("last", 0ULL));
  const Json sets = b.definition.value("sets", Json::array());
  if (!sets.empty()) s += "; --set " + sets.dump();
  return s + ")";
}

}  // namespace

Json scenario_setup(const sim::Scenario& sc) {
  Json obstacles = Json::array();
  for (const auto& o : sc.obstacles)
    obstacles.push_back({{"name", o.name}, {"start", pose_json(o.start)}, {"static", o.is_static},
                         {"footprint", footprint_json(o.shape.footprint())}});
  Json j;
  j["name"] = sc.name;
  j["duration"] = sc.duration;
  j["physics_hz"] = sc.sim.physics_hz;
  j["sensing_hz"] = sc.planner.cycles.sensing_hz;
  j["planning_hz"] = sc.planner.cycles.planning_hz;
  j["world"] = {{"size", {sc.world.size[0], sc.world.size[1]}}, {"walls", sc.world.walls}};
  j["robot"] = {{"start", pose_json(sc.robot.start)},
                {"goal", {sc.robot.goal.x(), sc.robot.goal.y()}},
                {"goal_tolerance", sc.robot.goal_tolerance},
                {"footprint", footprint_json(sc.robot.shape.footprint())}};
  j["obstacles"] = std::move(obstacles);
  return j;
}

std::vector<std::string> runs_csv_header() {
  Json row = summary_to_json(sim::RunSummary{});
  row["failure"] = "";
  std::vector<std::string> h;
  for (const auto& [key, value] : flatten(row)) h.push_back(key);
  return h;
}

std::string runs_csv(const std::vector<RunRecord>& records) {
  // The fixed header, then fields only some runs have (a planner's own figures), first seen first.
  std::vector<std::string> header = runs_csv_header();
  std::set<std::string> known(header.begin(), header.end());
  for (const auto& r : records)
    for (const auto& [key, value] : flatten(r.row))
      if (known.insert(key).second) header.push_back(key);
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + header[i];
  out += "\n";
  for (const auto& r : records) {
    std::map<std::string, Json> cells;
    for (auto& [key, value] : flatten(r.row)) cells[key] = std::move(value);
    for (std::size_t i = 0; i < header.size(); ++i) {
      const auto it = cells.find(header[i]);
      out += (i ? "," : "") + (it == cells.end() ? std::string() : csv_cell(it->second));
    }
    out += "\n";
  }
  return out;
}

void sort_records(std::vector<RunRecord>& records) {
  std::stable_sort(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) {
    return std::tie(a.scenario, a.mode, a.seed) < std::tie(b.scenario, b.mode, b.seed);
  });
}

void write_results(const std::string& dir, const BatchInfo& info, const std::vector<RunRecord>& runs) {
  std::vector<RunRecord> records = runs;
  add_oracle_fields(info, records);
  make_dirs(dir);
  const fs::path d(dir);
  write_file_atomic((d / "runs.csv").string(), runs_csv(records));

  std::string rows, paths;
  for (const auto& r : records) {
    rows += r.row.dump() + "\n";
    Json p = {{"scenario", info.scenarios[r.scenario]}, {"mode", info.modes[r.mode]}, {"seed", r.seed},
              {"outcome", r.row.value("outcome", "")}};
    for (const auto& [k, v] : r.path.items()) p[k] = v;
    paths += p.dump() + "\n";
  }
  write_file_atomic((d / "runs.jsonl").string(), rows);
  write_file_atomic((d / "paths.jsonl").string(), paths);

  const std::vector<GroupStats> groups = group_stats(info, records);
  Json summary;
  summary["batch"] = {{"id", info.id},
                      {"definition", info.definition},
                      {"shards", info.shards},
                      {"runs_in_batch", info.runs_in_batch},
                      {"runs", records.size()},
                      {"complete", records.size() == info.runs_in_batch}};
  summary["scenarios"] = Json::array();
  for (std::size_t s = 0; s < info.scenarios.size(); ++s) {
    Json sj = {{"name", info.scenarios[s]}, {"setup", s < info.setups.size() ? info.setups[s] : Json()}};
    sj["modes"] = Json::array();
    for (const auto& g : groups)
      if (g.scenario == info.scenarios[s]) sj["modes"].push_back(to_json(g));
    summary["scenarios"].push_back(std::move(sj));
  }
  write_file_atomic((d / "summary.json").string(), summary.dump(2) + "\n");
  write_file_atomic((d / "tables.md").string(), tables_markdown(info, groups));
}

bool read_results(const std::string& dir, BatchInfo& info, std::vector<RunRecord>& records, std::string& why) {
  const fs::path d(dir);
  try {
    if (!fs::is_directory(d)) throw std::runtime_error("not a folder");
    bool ok = false;
    const std::string text = read_file(d / "summary.json", ok);
    if (!ok) throw std::runtime_error("no summary.json: not the output of `ramp batch`");
    const Json summary = Json::parse(text);
    const Json& batch = summary.at("batch");
    info = BatchInfo{};
    info.definition = batch.at("definition");
    info.id = batch.at("id").get<std::string>();
    if (batch_id(info.definition) != info.id) throw std::runtime_error("summary.json: the batch id does not match its definition");
    for (const auto& s : info.definition.at("scenarios")) info.scenarios.push_back(s.at("name").get<std::string>());
    info.modes = info.definition.at("modes").get<std::vector<std::string>>();
    info.shards = batch.at("shards").get<std::vector<std::string>>();
    info.runs_in_batch = batch.at("runs_in_batch").get<std::size_t>();
    for (const auto& s : summary.at("scenarios")) info.setups.push_back(s.at("setup"));

    const auto index_of = [](const std::vector<std::string>& v, const std::string& x) {
      const auto it = std::find(v.begin(), v.end(), x);
      if (it == v.end()) throw std::runtime_error("a run of '" + x + "', which is not in the batch");
      return static_cast<std::size_t>(it - v.begin());
    };
    std::map<std::tuple<std::size_t, std::size_t, std::uint64_t>, Json> paths;
    for (Json& p : read_jsonl(d / "paths.jsonl")) {
      const auto key = std::make_tuple(index_of(info.scenarios, p.at("scenario").get<std::string>()),
                                       index_of(info.modes, p.at("mode").get<std::string>()), p.at("seed").get<std::uint64_t>());
      paths[key] = {{"dt", p.at("dt")}, {"x", p.at("x")}, {"y", p.at("y")}};
    }
    records.clear();
    for (Json& row : read_jsonl(d / "runs.jsonl")) {
      RunRecord r;
      r.scenario = index_of(info.scenarios, row.at("scenario").get<std::string>());
      r.mode = index_of(info.modes, row.at("mode").get<std::string>());
      r.seed = row.at("seed").get<std::uint64_t>();
      const auto it = paths.find(std::make_tuple(r.scenario, r.mode, r.seed));
      r.path = it != paths.end() ? it->second : Json{{"dt", 0.2}, {"x", Json::array()}, {"y", Json::array()}};
      r.row = std::move(row);
      records.push_back(std::move(r));
    }
  } catch (const std::exception& e) {
    why = dir + ": " + e.what();
    return false;
  }
  return true;
}

bool merge_results(const std::vector<std::string>& dirs, BatchInfo& info, std::vector<RunRecord>& records,
                   std::size_t& missing, std::string& why) {
  records.clear();
  std::map<std::tuple<std::size_t, std::size_t, std::uint64_t>, std::string> owner;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    BatchInfo part;
    std::vector<RunRecord> rows;
    if (!read_results(dirs[k], part, rows, why)) return false;
    if (k == 0) {
      info = part;
      info.shards.clear();
    } else if (part.id != info.id) {
      why = dirs[0] + " and " + dirs[k] + " are results of different batches:\n  " + dirs[0] + ": " + describe(info) +
            "\n  " + dirs[k] + ": " + describe(part);
      return false;
    }
    for (const auto& s : part.shards) info.shards.push_back(s);
    for (auto& r : rows) {
      const auto key = std::make_tuple(r.scenario, r.mode, r.seed);
      const auto [it, fresh] = owner.emplace(key, dirs[k]);
      if (!fresh) {
        why = it->second + " and " + dirs[k] + " overlap: both hold " + info.scenarios[r.scenario] + " " +
              info.modes[r.mode] + " seed " + std::to_string(r.seed) +
              " (the same shard twice, or shards of different --shard counts)";
        return false;
      }
      records.push_back(std::move(r));
    }
  }
  sort_records(records);
  missing = info.runs_in_batch > records.size() ? info.runs_in_batch - records.size() : 0;
  return true;
}

}  // namespace ramp::app
