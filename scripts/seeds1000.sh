#!/usr/bin/env bash
# Regenerate results/seeds1000/: the three paper scenarios, seeds 1-RUNS (default 1000), in
# hybrid, holonomic and oracle, once with RAMP-H's profile tuned and once with paper (the
# defaults): tables.md (goal / collision, avoidable or not / timeout / stopped short, time to
# goal and its ratio to the oracle, the time split), summary.json, runs.csv, provenance.txt.
# No plots, and the per-run JSON lines and paths are dropped (tens of MB at 9,000 runs).
#   scripts/seeds1000.sh
#   RUNS=200 OUT=/tmp/s scripts/seeds1000.sh
#   PROFILES=tuned scripts/seeds1000.sh      # one profile only
# Build first (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

ramp="${RAMP:-build/ramp}"
runs="${RUNS:-1000}"
out="${OUT:-results/seeds1000}"
. scripts/provenance.sh
for profile in ${PROFILES:-tuned paper}; do
  dir="$out/$profile"
  rm -rf "$dir"
  mkdir -p "$(dirname "$dir")"
  args=(batch scenarios/paper-three-dynamic.yaml scenarios/paper-one-dynamic.yaml
        scenarios/paper-two-dynamic-one-static.yaml --runs "$runs" --modes hybrid,holonomic,oracle
        --set "planner.profile=$profile" --no-plots --quiet --out "$dir")
  if [ -n "${JOBS:-}" ]; then args+=(--jobs "$JOBS"); fi
  run_recorded "$dir" "$ramp" "${args[@]}"
  rm -f "$dir/runs.jsonl" "$dir/paths.jsonl"
done
