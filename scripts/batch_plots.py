#!/usr/bin/python3
"""PNG plots of a `ramp batch` results folder, drawn with matplotlib (Agg, no display).

    /usr/bin/python3 scripts/batch_plots.py DIR

reads DIR/summary.json, DIR/runs.jsonl and DIR/paths.jsonl and writes into DIR:
  time_to_goal.png       time to goal per mode (box plot and every run), per scenario,
                         with the paper's mean +- sd where it reports one
  planning_cycle_ms.png  histogram (log scale) of each run's mean and 99th-percentile
                         planning-cycle compute time [ms]
  control_cycle_s.png    histogram of each run's mean control-cycle length [s]
  paths-<scenario>.png   every run's robot path (ground truth) over the region, the
                         obstacles at their start poses, start and goal; one panel per mode
Times and cycle statistics are over the runs that reached the goal, as in tables.md.
`ramp batch` calls this with Debian's /usr/bin/python3, which has python3-matplotlib.
"""

import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

# The paper's Sec. IV figures (10 runs, three moving obstacles); Table I per mode, Table II
# for RAMP-H (hybrid).
PAPER_SCENARIO = "paper-three-dynamic"
PAPER_TIME = {"hybrid": (22.72, 3.09), "holonomic": (35.31, 7.64)}  # [s] mean, sd
PAPER_PLANNING_MS = 44.0
PAPER_CONTROL_S = 1.7

OUTCOME_COLOURS = {"goal": "tab:blue", "collision": "tab:red", "timeout": "tab:orange"}
MODE_COLOURS = ["tab:blue", "tab:green", "tab:purple", "tab:brown", "tab:cyan", "tab:olive", "tab:pink", "tab:gray"]
DPI = 120


def read_jsonl(path):
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def goal_rows(rows, scenario, mode):
    return [r for r in rows if r["scenario"] == scenario and r["mode"] == mode and r["outcome"] == "goal"]


def subplots(n, width=5.0, height=4.0):
    fig, axes = plt.subplots(1, n, figsize=(width * n, height), squeeze=False)
    return fig, axes[0]


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def plot_time_to_goal(out, scenarios, modes, rows):
    fig, axes = subplots(len(scenarios), width=4.5)
    for ax, scenario in zip(axes, scenarios):
        data = [[r["time_to_goal"] for r in goal_rows(rows, scenario, m)] for m in modes]
        positions = list(range(1, len(modes) + 1))
        if any(data):
            ax.boxplot([d if d else [math.nan] for d in data], positions=positions, widths=0.5,
                       showfliers=False, medianprops={"color": "black"})
        for i, d in enumerate(data):
            # every run, spread sideways by its rank so the points do not hide each other
            xs = [positions[i] - 0.18 + 0.36 * (k / max(1, len(d) - 1)) for k in range(len(d))]
            ax.scatter(xs, d, s=6, alpha=0.5, color=MODE_COLOURS[i % len(MODE_COLOURS)], zorder=3)
        if scenario == PAPER_SCENARIO:
            for i, m in enumerate(modes):
                if m in PAPER_TIME:
                    mean, sd = PAPER_TIME[m]
                    ax.errorbar(positions[i] + 0.38, mean, yerr=sd, fmt="D", color="black", ms=4, capsize=3,
                                label="paper: mean ± sd (10 runs)" if i == 0 else None)
            ax.legend(loc="upper left", fontsize=8)
        ax.set_xticks(positions)
        ax.set_xticklabels([f"{m}\n({len(d)} reached)" for m, d in zip(modes, data)])
        ax.set_ylabel("time to goal [s]")
        ax.set_title(scenario, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    save(fig, out / "time_to_goal.png")


def log_bins(values, count=30):
    positive = [v for v in values if v > 0]
    if not positive:
        return 10
    lo, hi = min(positive), max(positive)
    if hi <= lo:
        lo, hi = lo / 2, hi * 2
    a, b = math.log10(lo), math.log10(hi)
    return [10 ** (a + (b - a) * k / count) for k in range(count + 1)]


def plot_planning_cycles(out, scenarios, modes, rows):
    fig, axes = subplots(len(scenarios))
    for ax, scenario in zip(axes, scenarios):
        series = []
        for i, m in enumerate(modes):
            g = goal_rows(rows, scenario, m)
            series.append((m, i, [r["planning_cycle_ms"]["mean"] for r in g], [r["planning_cycle_ms"]["p99"] for r in g]))
        everything = [v for _, _, a, b in series for v in a + b]
        bins = log_bins(everything + ([PAPER_PLANNING_MS] if scenario == PAPER_SCENARIO else []))
        for m, i, means, p99 in series:
            colour = MODE_COLOURS[i % len(MODE_COLOURS)]
            if means:
                ax.hist([v for v in means if v > 0], bins=bins, histtype="step", color=colour, lw=1.5,
                        label=f"{m}: mean of a run")
                ax.hist([v for v in p99 if v > 0], bins=bins, histtype="step", color=colour, lw=1.0, ls="--",
                        label=f"{m}: 99th percentile of a run")
        if scenario == PAPER_SCENARIO:
            ax.axvline(PAPER_PLANNING_MS, color="black", ls=":", label="paper: 44 ms (ROS node cycle)")
        ax.set_xscale("log")
        ax.set_xlabel("planning-cycle compute time [ms]")
        ax.set_ylabel("runs")
        ax.set_title(scenario, fontsize=10)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    save(fig, out / "planning_cycle_ms.png")


def plot_control_cycles(out, scenarios, modes, rows):
    fig, axes = subplots(len(scenarios))
    for ax, scenario in zip(axes, scenarios):
        values = [[r["control_cycle_s"]["mean"] for r in goal_rows(rows, scenario, m) if r["control_cycle_s"]["n"]]
                  for m in modes]
        flat = [v for vs in values for v in vs] + ([PAPER_CONTROL_S] if scenario == PAPER_SCENARIO else [])
        if flat:
            lo, hi = min(flat), max(flat)
            bins = [lo + (hi - lo + 1e-9) * k / 25 for k in range(26)]
            for i, (m, vs) in enumerate(zip(modes, values)):
                if vs:
                    ax.hist(vs, bins=bins, histtype="step", lw=1.5, color=MODE_COLOURS[i % len(MODE_COLOURS)],
                            label=f"{m}: mean of a run")
        if scenario == PAPER_SCENARIO:
            ax.axvline(PAPER_CONTROL_S, color="black", ls=":", label="paper: 1.7 s")
        ax.set_xlabel("control-cycle length [s of sim time]")
        ax.set_ylabel("runs")
        ax.set_title(scenario, fontsize=10)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    save(fig, out / "control_cycle_s.png")


def footprint_patch(footprint, pose, **style):
    x, y, theta = pose
    if footprint.get("circle") or not footprint.get("vertices"):
        return Circle((x, y), footprint["radius"], **style)
    c, s = math.cos(theta), math.sin(theta)
    return Polygon([(x + c * px - s * py, y + s * px + c * py) for px, py in footprint["vertices"]], closed=True,
                   **style)


def plot_paths(out, setup, modes, paths):
    scenario = setup["name"]
    w, h = setup["world"]["size"]
    fig, axes = subplots(len(modes), width=4.8, height=4.8)
    for ax, mode in zip(axes, modes):
        ax.add_patch(Rectangle((0, 0), w, h, fill=False, color="black", lw=1))
        for ob in setup["obstacles"]:
            ax.add_patch(footprint_patch(ob["footprint"], ob["start"], color="dimgray" if ob["static"] else "silver",
                                         alpha=0.9, zorder=2))
            x, y, th = ob["start"]
            if not ob["static"]:
                r = ob["footprint"]["radius"]
                ax.annotate("", xy=(x + 1.6 * r * math.cos(th), y + 1.6 * r * math.sin(th)), xytext=(x, y),
                            arrowprops={"arrowstyle": "->", "color": "gray"}, zorder=2)
            ax.text(x, y, ob["name"], fontsize=6, ha="center", va="center", zorder=3)
        robot = setup["robot"]
        ax.add_patch(footprint_patch(robot["footprint"], robot["start"], fill=False, color="tab:blue", lw=1, zorder=3))
        gx, gy = robot["goal"]
        ax.add_patch(Circle((gx, gy), robot["goal_tolerance"], fill=False, color="tab:green", lw=1, ls="--", zorder=3))
        counts = {}
        order = {o: k for k, o in enumerate(OUTCOME_COLOURS)}  # runs that failed drawn last, on top
        for p in sorted(paths, key=lambda p: order.get(p["outcome"], len(order))):
            if p["scenario"] != scenario or p["mode"] != mode or not p["x"]:
                continue
            counts[p["outcome"]] = counts.get(p["outcome"], 0) + 1
            ax.plot(p["x"], p["y"], color=OUTCOME_COLOURS.get(p["outcome"], "black"), lw=0.6, alpha=0.3, zorder=1)
        for outcome, colour in OUTCOME_COLOURS.items():
            if counts.get(outcome):
                ax.plot([], [], color=colour, label=f"{outcome} ({counts[outcome]})")
        margin = 0.5
        ax.set_xlim(-margin, w + margin)
        ax.set_ylim(-margin, h + margin)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"{scenario}: {mode}", fontsize=10)
        if counts:
            ax.legend(fontsize=7, loc="lower right")
    save(fig, out / f"paths-{scenario}.png")


def main(argv):
    if len(argv) != 2:
        print("usage: batch_plots.py DIR", file=sys.stderr)
        return 2
    out = Path(argv[1])
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    rows = read_jsonl(out / "runs.jsonl")
    paths = read_jsonl(out / "paths.jsonl")
    definition = summary["batch"]["definition"]
    scenarios = [s["name"] for s in definition["scenarios"]]
    modes = definition["modes"]
    plot_time_to_goal(out, scenarios, modes, rows)
    plot_planning_cycles(out, scenarios, modes, rows)
    plot_control_cycles(out, scenarios, modes, rows)
    for s in summary["scenarios"]:
        plot_paths(out, s["setup"], modes, paths)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
