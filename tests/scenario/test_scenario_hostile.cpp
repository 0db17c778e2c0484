// Hostile input: every file is refused quickly with a clear message, never a crash or a hang.
// The whole suite also runs under AddressSanitizer and UndefinedBehaviorSanitizer in CI.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "test_scenario_helpers.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

namespace {

const std::string kBase = kMinimal;

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

/// A temporary directory for files, removed at the end of the test.
struct TempDir {
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("ramp_scenario_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = path / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

}  // namespace

TEST_CASE("empty files and files that are not a scenario map", "[scenario][hostile]") {
  CHECK_ERROR(only_error(""), "t.yaml", 1, 1, "empty file: a scenario is a map with at least name, world and robot");
  CHECK_ERROR(only_error("\n\n   \n"), "t.yaml", 1, 1, "empty file");
  CHECK_ERROR(only_error("# only a comment\n"), "t.yaml", 1, 1, "empty file");
  CHECK_ERROR(only_error("just some text\n"), "t.yaml", 1, 1,
              "the top level must be a map of scenario keys (name, description, seed, duration, world, robot, "
              "obstacles, planner, sim, hostile, bridge), got 'just some text'");
  CHECK_ERROR(only_error("- name: t\n- world: 1\n"), "t.yaml", 1, 1, "the top level must be a map of scenario keys");
  CHECK_ERROR(only_error("~\n"), "t.yaml", 1, 1, "the top level must be a map of scenario keys");
  CHECK_ERROR(only_error("{{{"), "t.yaml", 1, 1, "YAML syntax error");
  CHECK_ERROR(only_error("]"), "t.yaml", 1, 1, "YAML syntax error");
  CHECK_ERROR(only_error("a: b: c\n"), "t.yaml", 1, 5, "YAML syntax error");
  CHECK_ERROR(only_error("name: t\n  bad: x\n"), "t.yaml", 2, 6, "YAML syntax error: illegal map value");
  CHECK_ERROR(only_error("name: [a, b\n"), "t.yaml", 2, 1, "YAML syntax error: end of sequence flow not found");
  CHECK_ERROR(only_error(kBase + "obstacles: *nowhere\n"), "t.yaml", 4, 12, "YAML syntax error");
}

TEST_CASE("binary junk and text that is not UTF-8", "[scenario][hostile]") {
  CHECK_ERROR(only_error(std::string("name: t\x00\x01", 9)), "t.yaml", 1, 8,
              "binary data, not a YAML text file (byte 0x00)");
  CHECK_ERROR(only_error("name: \xff\xfe\n"), "t.yaml", 1, 7, "invalid UTF-8 (byte 0xFF)");
  CHECK_ERROR(only_error("name: t\nseed: 1\x07\n"), "t.yaml", 2, 8, "control character 0x07 is not allowed");
  CHECK_ERROR(only_error("name: \xc0\xaf\n"), "t.yaml", 1, 7, "invalid UTF-8 (byte 0xC0)");       // overlong '/'
  CHECK_ERROR(only_error("name: \xed\xa0\x80\n"), "t.yaml", 1, 7, "invalid UTF-8 (byte 0xED)");  // a surrogate
  // Valid UTF-8 text and a byte order mark are fine.
  CHECK(loads("\xEF\xBB\xBF" + kBase + "description: caf\xc3\xa9 \xe2\x86\x92 \xf0\x9f\xa4\x96\n").description ==
        "caf\xc3\xa9 \xe2\x86\x92 \xf0\x9f\xa4\x96");
  // Seeded random bytes: refused, never a crash.
  std::mt19937_64 rng(12345);
  for (int i = 0; i < 200; ++i) {
    std::string junk(1 + rng() % 2000, '\0');
    for (auto& c : junk) c = static_cast<char>(rng() & 0xFF);
    const LoadResult r = load(junk);
    CHECK_FALSE(r.scenario.has_value());
    CHECK_FALSE(r.errors.empty());
  }
}

TEST_CASE("tabs in indentation", "[scenario][hostile]") {
  CHECK_ERROR(only_error("name: t\nworld:\n\tsize: [4, 4]\n"), "t.yaml", 3, 1,
              "tab character in indentation (YAML indents with spaces only)");
  CHECK_ERROR(only_error("name: t\nworld:\n  \tsize: [4, 4]\n"), "t.yaml", 3, 3, "tab character in indentation");
  // A tab between tokens is legal YAML.
  CHECK(loads("name:\tt\nworld: {size: [4,\t4]}\nrobot: {start: [1, 1, 0], goal: [3, 3]}\n").name == "t");
}

TEST_CASE("huge files are refused before parsing", "[scenario][hostile]") {
  CHECK_ERROR(only_error(kBase + "description: " + std::string(2u << 20, 'a') + "\n"), "t.yaml", 1, 1,
              "too large: more than 1048576 bytes");
  // Just below the limit is parsed.
  const std::string big = kBase + "description: " + std::string((1u << 20) - kBase.size() - 14, 'a') + "\n";
  REQUIRE(big.size() == 1u << 20);
  CHECK(loads(big).description.size() == big.size() - kBase.size() - 14);
}

TEST_CASE("aliases that multiply are refused", "[scenario][hostile]") {
  // The billion laughs: each level lists the previous one nine times.
  std::string lol = kBase + "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i < 12; ++i)
    lol += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" +
           repeat("*a" + std::to_string(i - 1) + ", ", 8) + "*a" + std::to_string(i - 1) + "]\n";
  CHECK_ERROR(only_error(lol), "t.yaml", 9, 10, "too many YAML nodes (more than 100000 after expanding aliases)");
  // One big scalar aliased many times.
  std::string text = kBase + "x: &x " + std::string(100000, 'a') + "\ny: [" + repeat("*x, ", 100) + "*x]\n";
  CHECK_ERROR(only_error(text), "t.yaml", 5, 165, "too much text after expanding aliases (more than 4194304 bytes)");
  // A few aliases are fine.
  const Scenario s = loads(kBase + "obstacles:\n  - {name: a, start: [3, 1, 0], limits: &l {v: 0.2}}\n"
                                   "  - {name: b, start: [3, 3, 0], limits: *l}\n");
  CHECK(s.obstacles[1].limits.v == 0.2);
}

TEST_CASE("very deep nesting is refused before the parser recurses", "[scenario][hostile]") {
  CHECK_ERROR(only_error(std::string(100000, '[')), "t.yaml", 1, 64, "nesting deeper than 64 levels");
  CHECK_ERROR(only_error(std::string(100000, '{')), "t.yaml", 1, 64, "nesting deeper than 64 levels");
  CHECK_ERROR(only_error(repeat("{a: ", 100000)), "t.yaml", 1, 253, "nesting deeper than 64 levels");
  CHECK_ERROR(only_error(kBase + "x: " + std::string(100000, '[') + std::string(100000, ']') + "\n"), "t.yaml", 4, 67,
              "nesting deeper than 64 levels");
  CHECK_ERROR(only_error(repeat("- ", 100000) + "x\n"), "t.yaml", 1, 1, "nesting deeper than 64 levels");
  std::string stairs;
  for (int i = 0; i < 200; ++i) stairs += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  CHECK_ERROR(only_error(stairs), "t.yaml", 65, 65, "nesting deeper than 64 levels");
  // Anchors and tags before a bracket do not hide it.
  CHECK_ERROR(only_error("x: &a " + std::string(1000, '[')), "t.yaml", 1, 70, "nesting deeper than 64 levels");
  // Brackets inside quotes, comments and block scalars are text.
  CHECK(loads(kBase + "description: \"" + std::string(100, '[') + "\"  # " + std::string(100, '{') + "\n")
            .description == std::string(100, '['));
  CHECK(loads(kBase + "description: |\n  " + std::string(100, '[') + "\n  " + std::string(100, '{') + "\nseed: 2\n")
            .seed == 2);
  CHECK(loads(kBase + "description: 'it''s " + std::string(100, '[') + "'\n").description ==
        "it's " + std::string(100, '['));
}

TEST_CASE("deep nesting within the estimate is refused by the parser's exact count", "[scenario][hostile]") {
  // A list under a key at the key's own indentation adds a level without indenting: each line
  // "- k:" opens a list and a map, two levels, for one indentation level of the estimate.
  std::string text = "k:\n";
  for (int i = 0; i < 40; ++i) text += std::string(2 * static_cast<std::size_t>(i), ' ') + "- k:\n";
  // Line 33 opens the 65th level: a map at column 2 * 31 + 3.
  CHECK_ERROR(only_error(text), "t.yaml", 33, 65, "nesting deeper than 64 levels");
  // Block lists hidden in one line as "- - x" each count one level.
  CHECK_ERROR(only_error(repeat("- ", 63) + "x\n"), "t.yaml", 1, 1, "the top level must be a map");
  CHECK_ERROR(only_error(repeat("- ", 64) + "x\n"), "t.yaml", 1, 1, "nesting deeper than 64 levels");
}

TEST_CASE("paths that are not scenario files", "[scenario][hostile]") {
  TempDir dir;
  const LoadResult d = load_scenario_file(dir.path.string());
  REQUIRE(d.errors.size() == 1);
  CHECK(d.errors[0].str() == dir.path.string() + ":1:1: is a directory, not a scenario file");

  const std::string missing = (dir.path / "missing.yaml").string();
  const LoadResult m = load_scenario_file(missing);
  REQUIRE(m.errors.size() == 1);
  CHECK(m.errors[0].file == missing);
  CHECK(m.errors[0].line == 1);
  CHECK(m.errors[0].message.rfind("cannot open: ", 0) == 0);

  const std::string empty = dir.write("empty.yaml", "");
  CHECK(load_scenario_file(empty).errors.at(0).str() == empty +
                                                           ":1:1: empty file: a scenario is a map with at least name, "
                                                           "world and robot");

  const std::string huge = dir.write("huge.yaml", std::string(3u << 20, '#'));
  CHECK(load_scenario_file(huge).errors.at(0).str() == huge + ":1:1: too large: more than 1048576 bytes");

  const std::string good = dir.write("good.yaml", kBase);
  const LoadResult g = load_scenario_file(good, {"seed=5"});
  REQUIRE(g.scenario.has_value());
  CHECK(g.scenario->source == good);
  CHECK(g.scenario->seed == 5);

  // A device that never ends: reading stops after the size limit.
  if (std::filesystem::exists("/dev/zero"))
    CHECK(load_scenario_file("/dev/zero").errors.at(0).message == "too large: more than 1048576 bytes");
}

TEST_CASE("seeded random mutations of a valid scenario never crash or throw", "[scenario][hostile]") {
  const std::string seed_text =
      "name: fuzz\n"
      "seed: 3\n"
      "world: {size: [3.5, 3.5], walls: false, margin: 1.0}\n"
      "robot:\n"
      "  shape: {octagon: 0.2}\n"
      "  start: [0.0, 0.0, 0.785398]\n"
      "  goal: [3.5, 3.5]\n"
      "  limits: &lim {v: 0.33, w: 0.785398}\n"
      "obstacles:\n"
      "  - name: ob1\n"
      "    start: [3.5, 3.5, -2.356194]\n"
      "    limits: *lim\n"
      "    script:\n"
      "      - straight: {speed: 0.33, time: 2}\n"
      "      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}\n"
      "      - goto: {points: [[1, 1], [2, 2]], speed: 0.3}\n"
      "  - {name: ob2, shape: {polygon: [[0, 0], [0.3, 0], [0, 0.3]]}, start: [2, 0.5, 0], static: true}\n"
      "planner: {mode: hybrid, population: 3}\n"
      "sim: {physics_hz: 100}\n";
  REQUIRE(load(seed_text).errors.empty());
  const std::string alphabet = "[]{}:,-&*!|>'\"#?%@ \n\t.0123456789e-abcxyz~";
  std::mt19937_64 rng(2024);
  int loaded = 0, refused = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string t = seed_text;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !t.empty(); ++k) {
      const std::size_t at = rng() % t.size();
      switch (rng() % 4) {
        case 0: t[at] = alphabet[rng() % alphabet.size()]; break;                      // replace a byte
        case 1: t.insert(at, 1, alphabet[rng() % alphabet.size()]); break;             // insert a byte
        case 2: t.erase(at, 1 + rng() % 8); break;                                     // delete a few
        case 3: t.insert(at, t.substr(rng() % t.size(), 1 + rng() % 40)); break;       // duplicate a piece
      }
    }
    std::vector<std::string> overrides;
    if (rng() % 4 == 0) overrides.push_back(t.substr(rng() % t.size(), 1 + rng() % 20));
    LoadResult r;
    REQUIRE_NOTHROW(r = load(t, overrides));
    INFO(t);
    REQUIRE(r.scenario.has_value() == r.errors.empty());
    REQUIRE(r.errors.size() <= 50);
    for (const auto& e : r.errors) {
      REQUIRE(e.line >= 1);
      REQUIRE(e.column >= 1);
      REQUIRE_FALSE(e.message.empty());
    }
    (r.scenario ? loaded : refused)++;
  }
  CHECK(loaded > 0);
  CHECK(refused > 0);
}
