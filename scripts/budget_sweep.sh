#!/usr/bin/env bash
# RAMP-H's planning budget against what it buys: for each budget (population P, children per
# planning cycle C) a batch of the paper's three scenarios, hybrid, seeds 1-RUNS, then
# results/budget/budget.csv (success rate, collision rate, time to goal, planning-cycle p99 per
# scenario and budget) and budget.png (success and time to goal against the budget, the p99
# beside). Lockstep runs: the budget is counted, so the figures are deterministic except the
# compute times. RAMP-H's other settings are those of PROFILE (default tuned, whose budget is
# chosen from this sweep: the largest whose p99 stays under 1 ms); PROFILE=paper sweeps the
# budget alone. Build first (scripts/setup.sh).
#   scripts/budget_sweep.sh
#   RAMP=build-x/ramp RUNS=200 BUDGETS="3:3 32:40" PROFILE=paper OUT=/tmp/b scripts/budget_sweep.sh
set -euo pipefail
cd "$(dirname "$0")/.."

ramp="${RAMP:-build/ramp}"
runs="${RUNS:-100}"
budgets="${BUDGETS:-3:3 8:10 16:20 32:40 48:60 64:80 128:160}"
profile="${PROFILE:-tuned}"
out="${OUT:-results/budget}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

sweep() {
  for b in $budgets; do
    p="${b%%:*}" c="${b##*:}"
    echo "== population $p, children $c"
    "$ramp" batch scenarios/paper-three-dynamic.yaml scenarios/paper-one-dynamic.yaml \
      scenarios/paper-two-dynamic-one-static.yaml --runs "$runs" --modes hybrid --quiet \
      --set planner.profile="$profile" --set planner.population="$p" --set planner.children_per_cycle="$c" --out "$work/$p-$c" --no-plots
  done
}

. scripts/provenance.sh
RECORD_AS="scripts/budget_sweep.sh (RAMP=$ramp RUNS=$runs BUDGETS=\"$budgets\" PROFILE=$profile)" \
  run_recorded "$out" sweep

python3 - "$work" "$out" "$budgets" <<'PY'
import csv, json, os, sys
work, out, budgets = sys.argv[1], sys.argv[2], sys.argv[3].split()
rows = []
for b in budgets:
    p, c = (int(x) for x in b.split(":"))
    summary = json.load(open(os.path.join(work, f"{p}-{c}", "summary.json")))
    for sc in summary["scenarios"]:
        m = sc["modes"][0]
        t = m["over_goal_runs"]["time_to_goal"]
        rows.append({"scenario": sc["name"], "population": p, "children_per_cycle": c, "runs": m["runs"],
                     "success_rate": m["rates"]["success"], "collision_rate": m["rates"]["collision"],
                     "time_to_goal_mean": t.get("mean", ""), "time_to_goal_ci_lo": t.get("ci95", ["", ""])[0],
                     "time_to_goal_ci_hi": t.get("ci95", ["", ""])[1],
                     "planning_p99_ms": m["planning_cycle_ms_all_runs"]["p99"],
                     "planning_max_ms": m["planning_cycle_ms_all_runs"]["max"]})
with open(os.path.join(out, "budget.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
for name in dict.fromkeys(r["scenario"] for r in rows):
    rs = [r for r in rows if r["scenario"] == name]
    x = [r["children_per_cycle"] for r in rs]
    ax[0].plot(x, [100 * r["success_rate"] for r in rs], "o-", label=name)
    ax[1].errorbar(x, [r["time_to_goal_mean"] for r in rs],
                   yerr=[[r["time_to_goal_mean"] - r["time_to_goal_ci_lo"] for r in rs],
                         [r["time_to_goal_ci_hi"] - r["time_to_goal_mean"] for r in rs]], fmt="o-", capsize=3, label=name)
    ax[2].plot(x, [r["planning_p99_ms"] for r in rs], "o-", label=name)
labels = [f"{r['population']}/{r['children_per_cycle']}" for r in rows if r["scenario"] == rows[0]["scenario"]]
for a, title in zip(ax, ["success rate [%]", "time to goal [s] (mean, 95% CI)", "planning cycle p99 [ms] (median of runs)"]):
    a.set_xscale("log")
    a.set_xticks([r["children_per_cycle"] for r in rows if r["scenario"] == rows[0]["scenario"]])
    a.set_xticklabels(labels, rotation=45, ha="right")
    a.set_xlabel("population / children per planning cycle")
    a.set_title(title)
    a.grid(alpha=0.3)
ax[2].axhline(1.0, color="k", ls="--", lw=1)
ax[0].legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out, "budget.png"), dpi=110)
print(f"wrote {out}/budget.csv, {out}/budget.png")
PY
