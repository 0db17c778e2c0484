// `ramp generate` and `ramp batch gen:FAMILY` through the binary: the written scene validates,
// the same seed writes the same file, bad knobs exit 2 writing nothing, a batch of generated
// families runs one scene per seed with no file on disk.

#include <catch2/catch.hpp>

#include <set>
#include <sstream>

#include "../run_binary.hpp"

using namespace ramp::test;
namespace fs = std::filesystem;

namespace {

/// The values of one column of a CSV without quoted cells.
std::vector<std::string> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream head(line);
  int index = -1, k = 0;
  while (std::getline(head, cell, ',')) {
    if (cell == name) index = k;
    ++k;
  }
  REQUIRE(index >= 0);
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; std::getline(row, cell, ','); ++i)
      if (i == index) out.push_back(cell);
  }
  return out;
}

}  // namespace

TEST_CASE("ramp generate writes a scenario that ramp validate accepts, the same for the same seed", "[generate]") {
  TempDir dir;
  for (const char* family : {"crossing", "head-on", "crowd", "clutter", "warehouse", "doorway"}) {
    INFO(family);
    const Result a = run_ramp(std::string("generate ") + family + " --seed 7");
    REQUIRE(a.code == 0);
    CHECK(a.out.find("name: gen-" + std::string(family) + "\n") != std::string::npos);
    CHECK(a.out.find("seed: 7\n") != std::string::npos);
    const std::string file = dir / (std::string(family) + ".yaml");
    REQUIRE(run_ramp(std::string("generate ") + family + " --seed 7 --out " + file).code == 0);
    CHECK(read_text(file) == a.out);
    const Result v = run_ramp("validate " + file);
    INFO(v.err);
    CHECK(v.code == 0);
    CHECK(run_ramp(std::string("generate ") + family + " --seed 8").out != a.out);
  }
  const Result knobs = run_ramp("generate crowd --seed 2 --set obstacles=3 --set speed=0.2");
  REQUIRE(knobs.code == 0);
  CHECK(knobs.out.find("walker3") != std::string::npos);
  CHECK(knobs.out.find("walker4") == std::string::npos);
}

TEST_CASE("ramp generate --list names every family and knob with unit, default and range", "[generate]") {
  const Result r = run_ramp("generate --list");
  REQUIRE(r.code == 0);
  for (const char* s : {"crossing:", "head-on:", "crowd:", "clutter:", "warehouse:", "doorway:", "obstacles",
                        "default 8", "1 to 40", "[m/s]", "aisle_width"})
    CHECK(r.out.find(s) != std::string::npos);
}

TEST_CASE("ramp generate: bad families and knobs exit 2 and write nothing", "[generate][errors]") {
  TempDir dir;
  const std::string out = dir / "scene.yaml";
  Result r = run_ramp("generate crowd --seed 1 --set obstacles=100 --out " + out);
  CHECK(r.code == 2);
  CHECK(r.err.find("--set:1:11: obstacles: must be an integer between 1 and 40, got '100'") != std::string::npos);
  r = run_ramp("generate crowd --set speeed=1 --out " + out);
  CHECK(r.code == 2);
  CHECK(r.err.find("did you mean 'speed'?") != std::string::npos);
  r = run_ramp("generate crowd --set obstacles=40 --set size=3 --out " + out);
  CHECK(r.code == 2);
  CHECK(r.err.find("no scene for seed 1") != std::string::npos);
  r = run_ramp("generate mob --out " + out);
  CHECK(r.code == 2);
  CHECK(r.err.find("unknown family 'mob' (one of crossing, head-on, crowd, clutter, warehouse, doorway)") !=
        std::string::npos);
  CHECK(run_ramp("generate").code == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("ramp batch runs generated families: each seed its own scene, no file on disk", "[generate][batch]") {
  TempDir dir;
  const std::string out = dir / "batch";
  const Result r = run_ramp("batch gen:crowd:obstacles=3,speed=0.2 gen:doorway:movers=1 --seeds 1-3 --modes direct "
                            "--set duration=15 --isolation thread --no-plots --quiet --out " + out);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string csv = read_text(out + "/runs.csv");
  const std::vector<std::string> scenarios = column(csv, "scenario"), hashes = column(csv, "trace_hash");
  REQUIRE(scenarios.size() == 6);
  CHECK(scenarios[0].rfind("gen-crowd-", 0) == 0);
  CHECK(scenarios[3] == "gen-doorway-" + scenarios[3].substr(12));
  CHECK(std::set<std::string>(hashes.begin(), hashes.end()).size() == 6);  // six different scenes
  // The scene of a seed is the scene `ramp generate` writes for it: the same run, the same hash.
  const std::string file = dir / "crowd-2.yaml";
  REQUIRE(run_ramp("generate crowd --seed 2 --set obstacles=3 --set speed=0.2 --out " + file).code == 0);
  const std::string run_dir = dir / "run";
  REQUIRE(run_ramp("run " + file + " --mode direct --set duration=15 --quiet --out " + run_dir).code != 2);
  CHECK(read_text(run_dir + "/summary.json").find("\"trace_hash\": \"" + hashes[1] + "\"") != std::string::npos);
  // Bad specs: nothing runs.
  Result bad = run_ramp("batch gen:mob --runs 1 --out " + (dir / "x"));
  CHECK(bad.code == 2);
  CHECK(bad.err.find("unknown family 'mob'") != std::string::npos);
  bad = run_ramp("batch gen:crowd:obstacles=0 --runs 1 --out " + (dir / "x"));
  CHECK(bad.code == 2);
  CHECK(bad.err.find("gen:crowd:obstacles=0:1:11: obstacles: must be an integer between 1 and 40, got '0'") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(dir / "x"));
}
