#!/usr/bin/python3
"""Turns Singularis benchmark logs into a Planner Arena db, a markdown table and box plots.

    report.py LOG... --db DB [--markdown FILE] [--plots DIR [--image-base URL]] [--rank]

The logs go through OMPL's statistics script (Debian ompl-demos: ompl_benchmark_statistics) into
DB, written atomically. The table has, per experiment and planner: exact solutions, paths that
passed the re-check (path_verified), median wall time, median dense path length and the median
clearance min |det L_y| of the solved runs. --plots writes one PNG per experiment (box plots of
time and length, matplotlib). --rank adds a ranking over all experiments (a competition): mean
success rate, then the PAR-2 time (an unsolved run counts twice the time limit).
"""
import argparse
import os
import sqlite3
import statistics
import subprocess
import sys


def median(values):
    return statistics.median(values) if values else None


def fmt(value, digits=3):
    return "–" if value is None else f"{value:.{digits}g}"


def load(db):
    con = sqlite3.connect(db)
    exact = con.execute("SELECT value FROM enums WHERE name = 'status' AND description = 'Exact solution'").fetchone()[0]
    rows = con.execute(
        "SELECT e.name, e.timelimit, p.name, r.time, r.status, r.path_verified, r.dense_length, r.min_abs_det_Ly "
        "FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
        "ORDER BY e.name, p.name, r.id").fetchall()
    data = {}
    for experiment, maxtime, planner, time, status, verified, length, clearance in rows:
        d = data.setdefault((experiment, planner.replace("geometric_", "")),
                            {"maxtime": maxtime, "time": [], "solved": 0, "verified": 0, "length": [], "clearance": [], "par2": []})
        solved = status == exact
        d["time"].append(time)
        d["par2"].append(time if solved else 2 * maxtime)
        if solved:
            d["solved"] += 1
            d["verified"] += verified == 1
            d["length"].append(length)
            d["clearance"].append(clearance)
    return data


def table(data):
    lines = ["| experiment | planner | solved | verified | median time (s) | median length | median min \\|det L_y\\| |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for (experiment, planner), d in data.items():
        runs = len(d["time"])
        lines.append(f"| {experiment} | {planner} | {d['solved']}/{runs} ({100 * d['solved'] / runs:.0f} %) | "
                     f"{d['verified']}/{d['solved']} | {fmt(median(d['time']))} | {fmt(median(d['length']))} | "
                     f"{fmt(median(d['clearance']))} |")
    return "\n".join(lines) + "\n"


def ranking(data):
    planners = {}
    for (experiment, planner), d in data.items():
        if "@" in experiment:  # PROBLEM@SPACE: rank a planner on each space
            planner += "@" + experiment.rsplit("@", 1)[1]
        p = planners.setdefault(planner, {"rates": [], "par2": [], "problems": 0})
        p["rates"].append(d["solved"] / len(d["time"]))
        p["par2"] += d["par2"]
        p["problems"] += d["solved"] > 0
    order = sorted(planners.items(), key=lambda kv: (-statistics.mean(kv[1]["rates"]), statistics.mean(kv[1]["par2"])))
    lines = ["| rank | planner@space | experiments solved | mean success rate | mean PAR-2 time (s) |", "|---:|---|---:|---:|---:|"]
    for rank, (planner, p) in enumerate(order, 1):
        lines.append(f"| {rank} | {planner} | {p['problems']}/{len(p['rates'])} | {100 * statistics.mean(p['rates']):.0f} % | "
                     f"{statistics.mean(p['par2']):.3g} |")
    return "\n".join(lines) + "\n"


def plots(data, folder):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(folder, exist_ok=True)
    written = []
    for experiment in sorted({e for e, _ in data}):
        planners = [p for e, p in data if e == experiment]
        figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
        left.boxplot([data[(experiment, p)]["time"] for p in planners])
        left.set_title(f"{experiment}: time (s), all runs")
        left.set_yscale("log")
        right.boxplot([data[(experiment, p)]["length"] or [float("nan")] for p in planners])
        right.set_title(f"{experiment}: dense path length, solved runs")
        for axis in (left, right):
            axis.set_xticks(range(1, len(planners) + 1))
            axis.set_xticklabels(planners, rotation=30, ha="right", fontsize=8)
        figure.tight_layout()
        path = os.path.join(folder, experiment.replace("@", "-") + ".png")
        figure.savefig(path + ".tmp.png", dpi=90)
        plt.close(figure)
        os.replace(path + ".tmp.png", path)
        written.append(path)
    return written


def complete(log):
    """The log has its 'N planners' line and N blocks, each ended by the line '.', the last one at
    its end: OMPL's Benchmark wrote all of it."""
    with open(log, errors="replace") as f:
        lines = [line.strip() for line in f]
    while lines and not lines[-1]:
        lines.pop()
    planners = [line for line in lines if line.endswith(" planners") and line.split()[0].isdigit()]
    return (bool(lines) and lines[-1] == "." and len(planners) == 1
            and lines.count(".") == int(planners[0].split()[0]))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("logs", nargs="+")
    parser.add_argument("--db", required=True)
    parser.add_argument("--markdown")
    parser.add_argument("--plots")
    parser.add_argument("--image-base", help="folder of the plots as the markdown links name it")
    parser.add_argument("--rank", action="store_true")
    args = parser.parse_args()
    for log in args.logs:
        if not os.path.isfile(log):
            sys.exit(f"report.py: no log '{log}'")
        if not complete(log):
            # OMPL's statistics script loops for ever on a truncated log.
            sys.exit(f"report.py: '{log}' is not a complete OMPL log (empty, or it does not end with the line '.')")
    temporary = f"{args.db}.tmp.{os.getpid()}"
    try:
        subprocess.run(["ompl_benchmark_statistics", *args.logs, "-d", temporary], check=True,
                       stdout=subprocess.DEVNULL, timeout=3600)
        os.replace(temporary, args.db)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
    data = load(args.db)
    text = table(data)
    if args.rank:
        text += "\n" + ranking(data)
    if args.plots:
        for path in plots(data, args.plots):
            name = os.path.basename(path)
            target = f"{args.image_base}/{name}" if args.image_base else path
            text += f"\n![{name}]({target})\n"
    if args.markdown:
        with open(args.markdown + ".tmp", "w") as out:
            out.write(text)
        os.replace(args.markdown + ".tmp", args.markdown)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
