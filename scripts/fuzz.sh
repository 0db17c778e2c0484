#!/usr/bin/env bash
# Fuzz the scenario loader, the --set parser and the scene generators with libFuzzer (clang-14,
# ASan + UBSan), each for a bounded time, on a corpus seeded from scenarios/ and
# tests/fuzz/corpus/ (kept in build-fuzz/corpus/ from run to run). Any crash, leak, timeout,
# out-of-memory or broken promise (tests/fuzz/fuzz_inputs.hpp) fails the script and leaves its
# input in build-fuzz/findings/; make it a regression case under
# tests/scenario/fuzz_regressions/TARGET/ once fixed (test_fuzz_regressions.cpp runs them).
#   scripts/fuzz.sh                      every target, FUZZ_SECONDS each (default 30)
#   FUZZ_SECONDS=900 scripts/fuzz.sh     longer
#   FUZZ_JOBS=2 scripts/fuzz.sh          parallel fuzzing jobs per target (default 1)
#   scripts/fuzz.sh --coverage           line coverage of sim/scenario/ by the corpus (llvm-cov)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-30}"
jobs="${FUZZ_JOBS:-1}"
targets=(loader overrides generate)
common=(-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRAMP_BUILD_FUZZERS=ON
        -DRAMP_BUILD_TESTS=OFF -DRAMP_WITH_ROS=OFF)

# The dictionary: every key of the format (from its JSON Schema) and YAML's punctuation.
dictionary() {
  python3 - "$1" <<'PY'
import json, sys
keys = set()
def walk(node):
    if isinstance(node, dict):
        for k, v in node.get("properties", {}).items():
            keys.add(k)
        for v in node.values():
            walk(v)
    elif isinstance(node, list):
        for v in node:
            walk(v)
walk(json.load(open("scenarios/scenario.schema.json")))
knobs = ["obstacles", "speed", "length", "width", "stagger", "size", "turn", "statics", "movers", "aisles",
         "aisle_width", "carts", "door"]
words = sorted(keys) + knobs + ["forever", "true", "false", ".inf", ".nan", "~", "null", "hybrid", "holonomic", "direct"]
with open(sys.argv[1], "w") as out:
    for w in words:
        out.write('"%s"\n' % w)
    for tok in [": ", "- ", "[", "]", "{", "}", ", ", "&a ", "*a", "!!str ", "'", '"', "|\n  ", "\n  ", "# ", "---\n", "=", "."]:
        out.write('"%s"\n' % "".join(c if c.isprintable() and c not in '"\\' else "\\x%02X" % ord(c) for c in tok))
PY
}

seed_corpus() {  # seed_corpus TARGET DIR
  mkdir -p "$2"
  if [ "$1" = loader ]; then cp scenarios/*.yaml tests/fuzz/corpus/loader/* "$2"/; fi
  if [ "$1" != loader ]; then cp tests/fuzz/corpus/"$1"/* "$2"/; fi
  if [ -d tests/scenario/fuzz_regressions/"$1" ]; then cp tests/scenario/fuzz_regressions/"$1"/* "$2"/ 2>/dev/null || true; fi
}

if [ "${1:-}" = "--coverage" ]; then
  cmake -S . -B build-fuzz-cov "${common[@]}" -DRAMP_FUZZ_COVERAGE=ON > /dev/null
  cmake --build build-fuzz-cov -j "$(nproc)" --target "${targets[@]/#/ramp_fuzz_}"
  rm -f build-fuzz-cov/*.profraw
  objects=()
  for t in "${targets[@]}"; do
    corpus=build-fuzz/corpus/$t
    [ -d "$corpus" ] || seed_corpus "$t" "$corpus"
    LLVM_PROFILE_FILE="build-fuzz-cov/$t.profraw" build-fuzz-cov/ramp_fuzz_"$t" -runs=0 "$corpus" 2> /dev/null
    objects+=(-object "build-fuzz-cov/ramp_fuzz_$t")
  done
  llvm-profdata-14 merge -sparse build-fuzz-cov/*.profraw -o build-fuzz-cov/fuzz.profdata
  llvm-cov-14 report "${objects[@]:1}" -instr-profile=build-fuzz-cov/fuzz.profdata "$PWD"/sim/scenario/
  exit 0
fi

cmake -S . -B build-fuzz "${common[@]}" > /dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/ramp_fuzz_}"
dictionary build-fuzz/scenario.dict
mkdir -p build-fuzz/findings
status=0
parallel=()
[ "$jobs" -gt 1 ] && parallel=(-jobs="$jobs" -workers="$jobs")
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  seed_corpus "$t" "$corpus"
  echo "== fuzz $t: ${seconds} s, corpus $corpus"
  # -timeout: an input that takes longer is a hang (the slowest take a few ms; 25 s leaves room
  # for a loaded machine); -rss_limit_mb: one that needs more is an out-of-memory.
  set +e
  ASAN_OPTIONS=detect_leaks=1 build-fuzz/ramp_fuzz_"$t" "$corpus" -dict=build-fuzz/scenario.dict \
    -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2048 -max_len=16384 "${parallel[@]}" \
    -print_final_stats=1 -artifact_prefix=build-fuzz/findings/"$t"- > build-fuzz/fuzz-"$t".log 2>&1
  code=$?
  set -e
  grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|ERROR|SUMMARY|Test unit written" \
    build-fuzz/fuzz-"$t".log || true
  if [ "$code" -ne 0 ]; then
    echo "fuzz $t: FAILED (exit $code), see build-fuzz/fuzz-$t.log and build-fuzz/findings/"
    status=1
  fi
done
exit $status
