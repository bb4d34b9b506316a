#!/usr/bin/env python3
"""How a wander moves: speed distribution, turns per minute, coverage, antigen
types presented and antigen copies per cycle, per run folder (signals.csv,
trajectory.csv, presentations.csv of `dcabot run`) or per `dcabot serve --log`
file (pose and speed only; a served robot has no DCA).

  bench/paths.py RUN_DIR_OR_SERVE_CSV ... [--pen-m 3 --cell-m 0.1]

A turn is a stretch of at least 0.3 s turning faster than 10 deg/s (a serve
log samples once a second, so there each turning sample is a turn's second); coverage is the share of the pen's cell_m squares that the
robot's centre entered (true pose); "still" is |v| < 10 mm/s.
"""
import argparse
import csv
import math
import os
import statistics
import sys

TURN_RADPS = math.radians(10)
TURN_MIN_S = 0.3


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def quantile(values, q):
    s = sorted(values)
    if not s:
        return float("nan")
    i = min(len(s) - 1, max(0, int(round(q * (len(s) - 1)))))
    return s[i]


def turns(t, omega):
    count, run_s, last_t = 0, 0.0, None
    for ti, w in zip(t, omega):
        dt = 0.1 if last_t is None else ti - last_t
        last_t = ti
        if abs(w) > TURN_RADPS:
            run_s += dt
        else:
            if run_s >= TURN_MIN_S:
                count += 1
            run_s = 0.0
    return count + (1 if run_s >= TURN_MIN_S else 0)


def coverage(xs, ys, pen_m, cell_m):
    """Cells entered, the path between samples walked in steps of a quarter cell."""
    n = int(round(pen_m / cell_m))
    cells = set()
    for i in range(len(xs)):
        x0, y0 = (xs[i - 1], ys[i - 1]) if i else (xs[0], ys[0])
        steps = max(1, int(math.hypot(xs[i] - x0, ys[i] - y0) / (cell_m / 4)))
        for k in range(1, steps + 1):
            x, y = x0 + (xs[i] - x0) * k / steps, y0 + (ys[i] - y0) * k / steps
            cells.add((min(n - 1, max(0, int(x / cell_m))), min(n - 1, max(0, int(y / cell_m)))))
    return len(cells) / (n * n)


def describe(t, v, omega, xs, ys, args):
    minutes = (t[-1] - t[0] + 0.1) / 60.0
    moving = [x for x in v if abs(x) >= 0.01]
    return {
        "duration_s": round(t[-1], 1),
        "v_mean_mps": round(statistics.fmean(v), 3),
        "v_p10_p50_p90": "/".join(f"{quantile(v, q):.3f}" for q in (0.1, 0.5, 0.9)),
        "still_share": round(1 - len(moving) / len(v), 3),
        "turns_per_min": round(turns(t, omega) / minutes, 1),
        "coverage": round(coverage(xs, ys, args.pen_m, args.cell_m), 3),
        "distance_m": round(sum(math.hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1])
                                for i in range(1, len(xs))), 1),
    }


def run_folder(d, args):
    sig, traj = rows(os.path.join(d, "signals.csv")), rows(os.path.join(d, "trajectory.csv"))
    t = [float(r["t_s"]) for r in sig]
    out = describe(t, [float(r["v_mps"]) for r in sig], [float(r["omega_radps"]) for r in sig],
                   [float(r["true_x_m"]) for r in traj], [float(r["true_y_m"]) for r in traj], args)
    pres = os.path.join(d, "presentations.csv")
    out["antigen_types_presented"] = len({r["antigen"] for r in rows(pres)}) if os.path.exists(pres) else "-"
    out["copies_per_cycle"] = round(statistics.fmean(int(r["copies"]) for r in sig), 1)
    return out


def serve_log(path, args):
    r = [x for x in rows(path) if x["client"] == "1"]
    if not r:
        sys.exit(f"{path}: no line with a client connected")
    t = [float(x["t_s"]) for x in r]
    t0 = t[0]
    out = describe([x - t0 for x in t], [float(x["v_mps"]) for x in r],
                   [float(x["omega_radps"]) for x in r], [float(x["x_m"]) for x in r],
                   [float(x["y_m"]) for x in r], args)
    # Stuck: 2 s or more at once with the centre moving less than 2 cm.
    stuck_s, i = 0.0, 0
    while i < len(r):
        j = i
        while j + 1 < len(r) and math.hypot(float(r[j + 1]["x_m"]) - float(r[i]["x_m"]),
                                            float(r[j + 1]["y_m"]) - float(r[i]["y_m"])) < 0.02:
            j += 1
        if t[j] - t[i] >= 2.0:
            stuck_s += t[j] - t[i]
        i = j + 1
    out["stuck_s"] = round(stuck_s, 1)
    out["antigen_types_presented"] = out["copies_per_cycle"] = "-"
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+")
    p.add_argument("--pen-m", type=float, default=3.0)
    p.add_argument("--cell-m", type=float, default=0.1)
    args = p.parse_args()
    table = [(x, run_folder(x, args) if os.path.isdir(x) else serve_log(x, args)) for x in args.inputs]
    keys = list(table[0][1].keys())
    for _, m in table[1:]:
        keys += [k for k in m if k not in keys]
    print("| input | " + " | ".join(keys) + " |")
    print("|---" * (len(keys) + 1) + "|")
    for name, m in table:
        print(f"| {name} | " + " | ".join(str(m.get(k, "-")) for k in keys) + " |")


if __name__ == "__main__":
    main()
