#!/usr/bin/env bash
# Regenerate results/families/: every generated family of `ramp generate --list` at its default
# knobs, seeds 1-RUNS (default 100), in every mode this build has (`--modes all`), RAMP-H with
# the profile PROFILE (default tuned, as in results/compare/): tables.md holds, per family, the
# planners side by side (success, collision and timeout rates with their confidence intervals,
# time to goal, ratio to the oracle, ...). Build first (scripts/setup.sh).
#   scripts/families.sh
#   RUNS=20 OUT=/tmp/families scripts/families.sh
set -euo pipefail
cd "$(dirname "$0")/.."

ramp="${RAMP:-build/ramp}"
runs="${RUNS:-100}"
out="${OUT:-results/families}"
profile="${PROFILE:-tuned}"
specs=()
while read -r family; do specs+=("gen:$family"); done < <("$ramp" generate --list | sed -n 's/^\([a-z_-]*\): .*/\1/p')
args=(batch "${specs[@]}" --runs "$runs" --modes all --set "planner.profile=$profile" --out "$out")
if [ -n "${JOBS:-}" ]; then args+=(--jobs "$JOBS"); fi

. scripts/provenance.sh
run_recorded "$out" "$ramp" "${args[@]}"
