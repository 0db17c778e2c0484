#pragma once
// The documentation of the format, generated from its tables: the key tables of
// scenarios/README.md, each between markers, kept current by a test (regenerate with
// `ramp_scenario_tests "[.regen]"`).

#include <string>
#include <utility>
#include <vector>

#include "sim/scenario/format_tree.hpp"

namespace ramp::sim {

/// A generated block of scenarios/README.md: its name (in its markers) and its Markdown.
struct DocSection {
  std::string name;
  std::string markdown;
};

/// Every generated block, in the order of scenarios/README.md.
std::vector<DocSection> doc_sections();

/// "<!-- NAME:begin (generated ...; do not edit) -->\n" and "<!-- NAME:end -->".
std::string doc_begin(const std::string& name);
std::string doc_end(const std::string& name);

/// `readme` with every generated block replaced by its current text; the names of blocks
/// whose markers it lacks go to `missing`.
std::string regenerate_readme(const std::string& readme, std::vector<std::string>& missing);

/// A map's keys as a Markdown table: key, type, unit, default, allowed, meaning.
std::string format_table_markdown(const format::Block& block);

/// The table of the `planner:` keys (mode and every key of planner::for_each_param, with type,
/// unit, default, allowed range and meaning): the block "planner-params".
std::string planner_params_markdown();

}  // namespace ramp::sim
