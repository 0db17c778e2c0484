#!/usr/bin/env bash
# What each hostile condition (scenario key `hostile:`, scenarios/README.md) costs each mode:
# seeds 1..RUNS of paper-three-dynamic in every mode with every condition off, each alone at
# the moderate level of scenarios/hostile-three-dynamic.yaml, and all together; one batch each
# in OUT/<condition>/ (tables.md, summary.json, runs.csv), OUT/table.md (goal / collision /
# other outcomes per mode) and OUT/provenance.txt. RAMP-H runs with the profile PROFILE
# (default paper, the defaults; the other modes ignore it). Build first.
#   scripts/hostile_cost.sh
#   PROFILE=tuned OUT=results/hostile-tuned scripts/hostile_cost.sh
#   RUNS=20 CONDITIONS="off all" OUT=/tmp/hostile scripts/hostile_cost.sh
# TABLE_ONLY=1 (with the batches' PROFILE) remakes OUT/table.md from the runs.csv files in OUT.
set -euo pipefail
cd "$(dirname "$0")/.."

ramp="${RAMP:-build/ramp}"
runs="${RUNS:-50}"
out="${OUT:-results/hostile}"
modes="${MODES:-hybrid,holonomic,direct,dwa,ompl,oracle}"
conditions="${CONDITIONS:-off dropout latency noise halts reversals jump all}"
profile="${PROFILE:-paper}"

sets_of() {
  case "$1" in
    off) ;;
    dropout) echo "hostile.dropout=0.2" ;;
    latency) echo "hostile.latency=0.2" ;;
    noise) echo "hostile.noise.position=0.03 hostile.noise.heading=0.05 hostile.noise.speed=0.03 hostile.noise.turn_rate=0.05" ;;
    halts) echo "hostile.halts.rate=0.05 hostile.halts.time=2" ;;
    reversals) echo "hostile.reversals.rate=0.03 hostile.reversals.time=1.5" ;;
    jump) echo "hostile.odometry_jump.at=8 hostile.odometry_jump.dx=0.1 hostile.odometry_jump.dy=-0.05 hostile.odometry_jump.dtheta=0.05" ;;
    all) echo "$(sets_of dropout) $(sets_of latency) $(sets_of noise) $(sets_of halts) $(sets_of reversals) $(sets_of jump)" ;;
    *) echo "unknown condition $1" >&2; exit 2 ;;
  esac
}

batches() {
  for c in $conditions; do
    args=(batch scenarios/paper-three-dynamic.yaml --runs "$runs" --modes "$modes" --set "planner.profile=$profile"
          --no-plots --quiet --out "$out/$c")
    for s in $(sets_of "$c"); do args+=(--set "$s"); done
    if [ -n "${JOBS:-}" ]; then args+=(--jobs "$JOBS"); fi
    "$ramp" "${args[@]}"
    rm -f "$out/$c/runs.jsonl" "$out/$c/paths.jsonl"  # runs.csv has every run's figures
  done
}

mkdir -p "$out"
if [ -z "${TABLE_ONLY:-}" ]; then
  . scripts/provenance.sh
  RECORD_AS="scripts/hostile_cost.sh (RAMP=$ramp RUNS=$runs MODES=$modes PROFILE=$profile CONDITIONS=\"$conditions\")" \
    run_recorded "$out" batches
fi

PATH=/usr/bin:$PATH python3 - "$out" "$runs" "$profile" $conditions <<'PY'
import csv, sys, collections
out, runs, profile, conds = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
rows = {}
modes = []
for c in conds:
    for r in csv.DictReader(open(f"{out}/{c}/runs.csv")):
        if r["mode"] not in modes:
            modes.append(r["mode"])
        rows.setdefault((c, r["mode"]), collections.Counter())[r["outcome"]] += 1
lines = [f"# Hostile conditions on paper-three-dynamic, seeds 1-{runs}, RAMP-H with profile {profile}", "",
         "goal / collision, then the other outcomes (stopped_short: the planner stopped where its odometry "
         "put the goal; timeout), per mode; each condition alone at the level of "
         "scenarios/hostile-three-dynamic.yaml, `all` together. Made by scripts/hostile_cost.sh; "
         "a `hung` run is one past the batch's wall-clock budget (the oracle's search).", "",
         "| condition | " + " | ".join(modes) + " |", "|---|" + "---|" * len(modes)]
for c in conds:
    cells = []
    for m in modes:
        k = rows.get((c, m), collections.Counter())
        other = ", ".join(f"{n} {o}" for o, n in sorted(k.items()) if o not in ("goal", "collision"))
        cells.append(f"{k['goal']} / {k['collision']}" + (f" ({other})" if other else ""))
    lines.append(f"| {c} | " + " | ".join(cells) + " |")
open(f"{out}/table.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
