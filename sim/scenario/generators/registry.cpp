#include "sim/scenario/generators/registry.hpp"

#include <cstdio>

#include "sim/scenario/generators/families.hpp"
#include "sim/scenario/scenario_docs.hpp"

namespace ramp::sim::gen {

const std::vector<Family>& families() {
  static const std::vector<Family> all{
      {"crossing", "traffic crossing the robot's straight path at right angles, from either side", crossing_knobs,
       crossing},
      {"head-on", "a walled corridor; obstacles drive at the robot along it", head_on_knobs, head_on},
      {"crowd", "a square world, corner to corner, among obstacles in S-like motion", crowd_knobs, crowd},
      {"clutter", "static boxes, discs and convex polygons strewn about, with movers among them", clutter_knobs,
       clutter},
      {"warehouse", "walled aisles between rows of racks, carts driving up and down them", warehouse_knobs, warehouse},
      {"doorway", "a wall with one door between start and goal, movers coming through it", doorway_knobs, doorway},
  };
  return all;
}

const Family* find_family(const std::string& name) {
  for (const Family& f : families())
    if (name == f.name) return &f;
  return nullptr;
}

std::string family_names() {
  std::string s;
  for (const Family& f : families()) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

bool is_gen_spec(const std::string& text) { return text.rfind(kGenPrefix, 0) == 0; }

bool parse_gen_spec(const std::string& text, GenSpec& out, std::string& why) {
  if (!is_gen_spec(text)) {
    why = "'" + text + "' is not gen:FAMILY[:KNOB=VALUE,...]";
    return false;
  }
  const std::string rest = text.substr(std::string(kGenPrefix).size());
  const std::size_t colon = rest.find(':');
  const std::string name = rest.substr(0, colon);
  out = GenSpec{text, find_family(name), {}};
  if (!out.family) {
    why = "'" + text + "': unknown family '" + name + "' (one of " + family_names() + ")";
    return false;
  }
  if (colon == std::string::npos) return true;
  const std::string options = rest.substr(colon + 1);
  std::size_t start = 0;
  while (start <= options.size()) {
    const std::size_t comma = std::min(options.find(',', start), options.size());
    const std::string set = options.substr(start, comma - start);
    if (set.find('=') == std::string::npos) {
      why = "'" + text + "': '" + set + "' is not KNOB=VALUE (e.g. gen:crowd:obstacles=12,speed=0.3)";
      return false;
    }
    out.sets.push_back(set);
    start = comma + 1;
  }
  return true;
}

std::string families_markdown() {
  std::string md;
  for (const Family& f : families())
    md += std::string(md.empty() ? "" : "\n") + "`" + f.name + "`: " + f.doc + ".\n\n" + format_table_markdown(f.knobs());
  return md;
}

std::string families_text() {
  std::string out;
  for (const Family& f : families()) {
    out += std::string(f.name) + ": " + f.doc + "\n";
    for (const format::Entry& e : f.knobs().entries) {
      char line[512];
      const std::string unit = *e.key.unit ? std::string(" [") + e.key.unit + "]" : "";
      const std::string range = format::num(e.key.bound.lo) + " to " + format::num(e.key.bound.hi);
      std::snprintf(line, sizeof line, "  %-12s default %-6s %-14s %s%s\n", e.key.name, e.default_yaml.c_str(),
                    range.c_str(), e.key.doc, unit.c_str());
      out += line;
    }
  }
  return out;
}

}  // namespace ramp::sim::gen
