#!/usr/bin/env bash
# The whole test suite, as CI runs it: the Release build's tests, a bounded fuzzing run of the
# scenario loader, --set and the generators (scripts/fuzz.sh, FUZZ_SECONDS per target, default
# 30), then the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer. Run
# after scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

echo "== tests (Release, build/)"
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== fuzzing the scenario loader, --set and the generators (libFuzzer, build-fuzz/)"
scripts/fuzz.sh

echo "== tests (ASan + UBSan, build-sanitize/)"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRAMP_SANITIZE=ON > /dev/null
cmake --build build-sanitize -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j "$jobs"
