#!/usr/bin/env bash
# The soak: RUNS runs (default 10,000) of generated scenes, every family of `ramp generate --list`
# crossed with every mode this build has (`--modes all`), in one `ramp batch` on all cores, with
# process isolation (a crashed or hung run is recorded as such and its worker replaced). Then it
# checks what a soak is for and exits 1 if any fails:
#   - every run ended as a run ends (goal, collision, timeout, stopped_short): none crashed,
#     hung, errored or refused its input (fault);
#   - no NaN or infinity in any figure of runs.csv;
#   - no worker left behind: nothing of the batch's process group is alive after it exits.
# It prints the runs, the wall time, the largest resident memory of a worker and the outcomes
# per family and mode, and writes them to OUT/soak.txt beside the batch's own outputs.
# The oracle's search is bounded at ORACLE_EXPANSIONS nodes (default 100,000, as in
# scripts/families.sh): a full search of the 12 m warehouse takes up to minutes a seed.
#   scripts/soak.sh
#   RUNS=720 OUT=/tmp/soak scripts/soak.sh
# Build first (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

ramp="${RAMP:-build/ramp}"
total="${RUNS:-10000}"
out="${OUT:-$(mktemp -d)/soak}"
expansions="${ORACLE_EXPANSIONS:-100000}"

mapfile -t families < <("$ramp" generate --list | sed -n 's/^\([a-z_-]*\): .*/\1/p')
# How many modes this build has: a one-seed probe of the first family in all of them.
nmodes="$("$ramp" batch gen:"${families[0]}" --runs 1 --modes all --out "$out.probe" --quiet --no-plots >/dev/null 2>&1 &&
          python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["batch"]["definition"]["modes"]))' "$out.probe/summary.json")"
rm -rf "$out.probe"
combos=$(( ${#families[@]} * nmodes ))
seeds=$(( (total + combos - 1) / combos ))
specs=()
for f in "${families[@]}"; do specs+=("gen:$f"); done
echo "soak: ${#families[@]} families (${families[*]}) x $nmodes modes x $seeds seeds = $(( combos * seeds )) runs -> $out"

load="$(cut -d' ' -f1-3 /proc/loadavg)"
start=$(date +%s.%N)
set +e
setsid "$ramp" batch "${specs[@]}" --modes all --runs "$seeds" --set "planner.oracle.max_expansions=$expansions" \
  --out "$out" --no-plots > "$out.log" 2>&1 &
batch=$!
wait "$batch"
status=$?
set -e
end=$(date +%s.%N)
left="$(pgrep -g "$batch" || true)"
cat "$out.log" | grep -v '^\[' || true

python3 - "$out" "$status" "$start" "$end" "$load" "${left:-}" "$out.log" <<'PY'
import csv, json, math, sys, collections
out, status, start, end, load, left, log = sys.argv[1:8]
rows = list(csv.DictReader(open(f"{out}/runs.csv")))
normal = {"goal", "collision", "timeout", "stopped_short"}
problems = []
outcomes = collections.Counter(r["outcome"] for r in rows)
for r in rows:
    if r["outcome"] not in normal:
        problems.append(f"{r['scenario']} seed {r['seed']} {r['mode']}: {r['outcome']} {r.get('failure', '')}")
    for k, v in r.items():
        if v.lower() in ("nan", "-nan", "inf", "-inf"):
            problems.append(f"{r['scenario']} seed {r['seed']} {r['mode']}: {k} = {v}")
if int(status) != 0 and not problems:
    problems.append(f"ramp batch exited with {status}")
if left.strip():
    problems.append(f"processes of the batch left running: {left.split()}")
rss = [l for l in open(log) if "resident memory" in l]
table = collections.defaultdict(collections.Counter)
for r in rows:
    table[(r["scenario"], r["mode"])][r["outcome"]] += 1
lines = [f"soak: {len(rows)} runs in {float(end) - float(start):.0f} s on {load.split()[0]} load, "
         f"outcomes {dict(outcomes)}"]
lines += [l.strip() for l in rss]
lines.append(f"{'scenario':<26} {'mode':<10} {'runs':>5} {'goal':>5} {'coll':>5} {'tout':>5} {'short':>5} {'other':>5}")
for (sc, mode), c in sorted(table.items()):
    n = sum(c.values())
    other = n - sum(c[o] for o in normal)
    lines.append(f"{sc:<26} {mode:<10} {n:>5} {c['goal']:>5} {c['collision']:>5} {c['timeout']:>5} "
                 f"{c['stopped_short']:>5} {other:>5}")
lines.append(f"problems: {len(problems)}")
lines += ["  " + p for p in problems[:50]]
open(f"{out}/soak.txt", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
sys.exit(1 if problems else 0)
PY
