#include "sim/scenario/scenario_loader.hpp"

#include <filesystem>
#include <fstream>

#include "sim/scenario/field_reader.hpp"
#include "sim/scenario/scenario_overrides.hpp"
#include "sim/scenario/sections/top_level.hpp"
#include "sim/scenario/yaml_tree.hpp"

namespace ramp::sim {

std::string LoadError::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

namespace {

using yaml::Node;

/// Read at most max_bytes + 1 bytes of a file.
bool read_file(const std::string& path, std::size_t max_bytes, std::string& out, std::string& why) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) {
    why = "cannot open: " + ec.message();
    return false;
  }
  if (!fs::exists(st)) {
    why = "cannot open: no such file";
    return false;
  }
  if (fs::is_directory(st)) {
    why = "is a directory, not a scenario file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = "cannot open (permission denied?)";
    return false;
  }
  out.clear();
  char buf[65536];
  while (out.size() <= max_bytes) {  // one byte more than allowed is enough to refuse it
    in.read(buf, sizeof buf);
    if (in.gcount() <= 0) break;
    out.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    why = "cannot read";
    return false;
  }
  return true;
}

}  // namespace

LoadResult load_scenario_text(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  LoadResult result;
  format::Checker c(file, overrides);
  try {
    yaml::ParseResult parsed = yaml::parse(text);
    for (const auto& p : parsed.problems) c.problem(p);
    if (!parsed.root && parsed.problems.empty())
      c.error({}, "empty file: a scenario is a map with at least name, world and robot");

    std::vector<yaml::Problem> problems;
    std::vector<Override> parsed_overrides = parse_overrides(overrides, problems);
    if (parsed.root && parsed.root->kind == Node::Kind::map)
      for (const auto& o : parsed_overrides) apply_override(*parsed.root, o, problems);
    for (const auto& p : problems) c.problem(p);

    if (parsed.root) result.scenario = format::read_scenario(c, *parsed.root);
  } catch (const format::TooManyErrors&) {
  } catch (const std::bad_alloc&) {
    c.errors.push_back(c.make({}, "out of memory while loading"));
  } catch (const std::exception& e) {
    c.errors.push_back(c.make({}, std::string("internal error while loading: ") + e.what()));
  }
  result.errors = std::move(c.errors);
  if (!result.errors.empty()) result.scenario.reset();
  if (result.scenario) result.scenario->source = file;
  return result;
}

LoadResult load_scenario_file(const std::string& path, const std::vector<std::string>& overrides) {
  const yaml::Limits limits;
  std::string text, why;
  if (!read_file(path, limits.max_bytes, text, why)) {
    LoadResult r;
    r.errors.push_back(LoadError{path, 1, 1, why});
    return r;
  }
  return load_scenario_text(text, path, overrides);
}

}  // namespace ramp::sim
