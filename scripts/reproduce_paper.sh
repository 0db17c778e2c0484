#!/usr/bin/env bash
# Regenerate results/paper/: seeds 1-100 of each of the paper's three scenarios in the hybrid
# and holonomic modes, with Tables I and II beside the paper's (tables.md), summary.json,
# runs.csv and the plots; and provenance.txt (commit, machine, wall time). Build first
# (scripts/setup.sh). Run from anywhere:
#   scripts/reproduce_paper.sh
#   RAMP=build-batch/ramp RUNS=200 JOBS=2 scripts/reproduce_paper.sh
# RAMP-H runs with the paper's settings (planner.profile paper, the defaults: a population of
# 3); the planners compared on the same seeds, RAMP-H with the profile tuned, with the
# clairvoyant bound (results/compare/):
#   PROFILE=tuned SETS=planner.prediction_w_eps=100 MODES=hybrid,holonomic,dwa,ompl,oracle OUT=results/compare scripts/reproduce_paper.sh
# (SETS: more --set KEY=VALUE for every mode, space-separated; there, every planner predicts
# the obstacles straight ahead, as the profile tuned has RAMP-H do.)
# RAMP_COMMIT names the commit the binary was built from (scripts/provenance.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

ramp="${RAMP:-build/ramp}"
runs="${RUNS:-100}"
out="${OUT:-results/paper}"
modes="${MODES:-hybrid,holonomic}"
profile="${PROFILE:-paper}"
args=(batch scenarios/paper-three-dynamic.yaml scenarios/paper-one-dynamic.yaml
      scenarios/paper-two-dynamic-one-static.yaml --runs "$runs" --modes "$modes"
      --set "planner.profile=$profile" --out "$out")
for kv in ${SETS:-}; do args+=(--set "$kv"); done
if [ -n "${JOBS:-}" ]; then args+=(--jobs "$JOBS"); fi

. scripts/provenance.sh
run_recorded "$out" "$ramp" "${args[@]}"
