// The fuzzers' findings (tests/scenario/fuzz_regressions/TARGET/, one input a file), each run
// as its fuzz target runs it (tests/fuzz/fuzz_inputs.hpp): none may crash, hang or break a
// promise again. scripts/fuzz.sh seeds its corpus with them too.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "../fuzz/fuzz_inputs.hpp"

namespace fs = std::filesystem;

TEST_CASE("inputs the fuzzers found keep the loader's promises", "[scenario][fuzz]") {
  const fs::path dir = fs::path(RAMP_SOURCE_DIR) / "tests" / "scenario" / "fuzz_regressions";
  std::size_t inputs = 0;
  for (const char* target : {"loader", "overrides", "generate"}) {
    if (!fs::exists(dir / target)) continue;
    for (const auto& e : fs::directory_iterator(dir / target)) {
      INFO(target << ": " << e.path().filename().string());
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      const std::string input = text.str();
      const auto fail = [](const char* what) { FAIL(what); };
      if (std::string(target) == "loader") ramp::fuzz::run_loader(input, fail);
      else if (std::string(target) == "overrides") ramp::fuzz::run_overrides(input, fail);
      else ramp::fuzz::run_generate(input, fail);
      ++inputs;
    }
  }
  CHECK(inputs > 0);
}
