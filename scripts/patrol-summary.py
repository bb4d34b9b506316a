#!/usr/bin/env python3
"""The patrol study's table (README "Several robots: a patrol that shares what it learns").

Usage: scripts/patrol-summary.py OUT/pen. Prints, per cell (robots, sharing,
route), as Markdown: the final FP and FN of the robots' merged views pooled
(summary.csv) and of the fleet's union (summary_fleet.csv), each with its
Student-t 95% interval; the antigen types a robot knows at the end (its merged
view's, merged_fpfn.csv's types_seen per robot); the share of the model's
anomalous types some robot presented (run.done's coverage_types); the time until 90% of them
were presented (run.done's anomalous_90_s: mean and interval over the runs
that reached it, and how many did); and the radio's messages and kilobytes
per run (run.done's radio line)."""
import math
import os
import re
import sys

from study_tables import interval, rows

# Two-sided 95% Student-t critical values by degrees of freedom.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086]


def mean_ci(values, digits):
    if not values:
        return "-"
    m = sum(values) / len(values)
    if len(values) < 2:
        return f"{m:.{digits}f}"
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))
    h = T95[min(len(values) - 2, len(T95) - 1)] * sd / math.sqrt(len(values))
    return f"{m:.{digits}f} [{m - h:.{digits}f}, {m + h:.{digits}f}]"


def run_done(path):
    out = {}
    with open(path) as f:
        for line in f:
            if line.startswith("radio:"):
                out["sent"] = int(re.search(r"sent: (\d+)", line).group(1))
                out["bytes"] = int(re.search(r"bytes: (\d+)", line).group(1))
            elif line.startswith("coverage_types:"):
                got = re.search(r"anomalous_presented: (\d+), anomalous: (\d+)", line)
                out["anomalous_share"] = int(got.group(1)) / int(got.group(2))
            elif line.startswith("fleet:"):
                out["robots"] = int(re.search(r"robots: (\d+)", line).group(1))
            elif line.startswith("anomalous_90_s:"):
                value = line.split(":", 1)[1].strip()
                out["t90"] = None if value == "undefined" else float(value)
    return out


def cell_runs(top, factors, key):
    """Every run.done of the cell whose levels are `key`."""
    found = []
    for root, _, files in os.walk(top):
        if "run.done" not in files or not os.path.basename(root).startswith("run"):
            continue
        parts = dict(p.split("=", 1) for p in root.split(os.sep) if "=" in p)
        if all(parts.get(f) == k for f, k in zip(factors, key)):
            run = run_done(os.path.join(root, "run.done"))
            with open(os.path.join(root, "merged_fpfn.csv")) as f:
                last = f.read().strip().split("\n")[-1].split(",")
            run["known"] = int(last[7]) / run["robots"]  # types_seen pooled, per robot
            found.append(run)
    return found


def main():
    top = sys.argv[1]
    merged = rows(f"{top}/summary.csv")
    fleet = {tuple(r[k] for k in r if k.startswith("patrol.")): r
             for r in rows(f"{top}/summary_fleet.csv")}
    factors = [k for k in merged[0] if k.startswith("patrol.")]
    print("| robots | sharing | route | final FP (robots) | final FN (robots) | final FP (fleet) "
          "| final FN (fleet) | types a robot knows | anomalous presented | 90% anomalous (s) "
          "| messages / run | kB / run |")
    print("|" + "---|" * 12)
    for s in merged:
        key = tuple(s[f] for f in factors)
        f = fleet[key]
        runs = cell_runs(top, factors, key)
        reached = [r["t90"] for r in runs if r.get("t90") is not None]
        t90 = f"{mean_ci(reached, 0)} ({len(reached)} of {len(runs)})"
        print("| " + " | ".join(key) + " | "
              + interval(s["final_fp_mean"], s["final_fp_ci_low"], s["final_fp_ci_high"], 3)
              + " | "
              + interval(s["final_fn_mean"], s["final_fn_ci_low"], s["final_fn_ci_high"], 3)
              + " | "
              + interval(f["final_fp_mean"], f["final_fp_ci_low"], f["final_fp_ci_high"], 3)
              + " | "
              + interval(f["final_fn_mean"], f["final_fn_ci_low"], f["final_fn_ci_high"], 3)
              + f" | {mean_ci([r['known'] for r in runs], 0)}"
              + f" | {mean_ci([r['anomalous_share'] for r in runs], 2)}"
              + f" | {t90} | {mean_ci([r['sent'] for r in runs], 0)} | "
              + f"{mean_ci([r['bytes'] / 1000 for r in runs], 1)} |")


if __name__ == "__main__":
    main()
