#!/usr/bin/env bash
# Regenerate results/families/: every generated family of `ramp generate --list` at its default
# knobs, seeds 1-RUNS (default 100), in every mode this build has (`--modes all`), RAMP-H with
# the profile PROFILE (default paper, the defaults; tuned costs ten times the CPU in the
# warehouse, whose runs last up to 205 s): tables.md holds, per family, the
# planners side by side (success, collision and timeout rates with their confidence intervals,
# time to goal, ratio to the oracle, ...). Build first (scripts/setup.sh).
# The oracle's search is bounded at ORACLE_EXPANSIONS nodes (default 100,000 instead of its
# 1,000,000): in the 12 m warehouse a full search takes up to minutes a seed; a seed where it
# finds no way counts every collision there as not shown avoidable.
#   scripts/families.sh
#   RUNS=20 OUT=/tmp/families scripts/families.sh
set -euo pipefail
cd "$(dirname "$0")/.."

ramp="${RAMP:-build/ramp}"
runs="${RUNS:-100}"
out="${OUT:-results/families}"
profile="${PROFILE:-paper}"
expansions="${ORACLE_EXPANSIONS:-100000}"
specs=()
while read -r family; do specs+=("gen:$family"); done < <("$ramp" generate --list | sed -n 's/^\([a-z_-]*\): .*/\1/p')
args=(batch "${specs[@]}" --runs "$runs" --modes all --set "planner.profile=$profile"
      --set "planner.oracle.max_expansions=$expansions" --out "$out")
if [ -n "${JOBS:-}" ]; then args+=(--jobs "$JOBS"); fi

. scripts/provenance.sh
run_recorded "$out" "$ramp" "${args[@]}"
