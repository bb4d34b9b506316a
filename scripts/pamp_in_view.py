#!/usr/bin/env python3
"""Mean PAMP of a run folder over [T0, T1) s, split by whether a point is in
the camera's view (within HALF_FOV_DEG of the TRUE heading and RANGE_M of the
true pose, from trajectory.csv): the point starts at (X, Y) at T0 and moves at
(VX, VY) m/s. README "PAMP from a model of normal" uses it.

usage: scripts/pamp_in_view.py RUN_DIR T0 T1 X Y [VX VY] [--half-fov 24] [--range 2]
"""
import argparse
import csv
import math


def main():
    p = argparse.ArgumentParser()
    p.add_argument("run")
    for name in ("t0", "t1", "x", "y"):
        p.add_argument(name, type=float)
    p.add_argument("vx", type=float, nargs="?", default=0.0)
    p.add_argument("vy", type=float, nargs="?", default=0.0)
    p.add_argument("--half-fov", type=float, default=24.0)
    p.add_argument("--range", type=float, default=2.0)
    a = p.parse_args()
    with open(a.run + "/signals.csv") as s, open(a.run + "/trajectory.csv") as t:
        rows = zip(csv.DictReader(s), csv.DictReader(t))
        seen, unseen = [], []
        for sig, pose in rows:
            ts = float(sig["t_s"])
            if not a.t0 <= ts < a.t1:
                continue
            dx = a.x + a.vx * (ts - a.t0) - float(pose["true_x_m"])
            dy = a.y + a.vy * (ts - a.t0) - float(pose["true_y_m"])
            off = (math.degrees(math.atan2(dy, dx)) - float(pose["true_heading_deg"]) + 180) % 360 - 180
            in_view = abs(off) <= a.half_fov and math.hypot(dx, dy) <= a.range
            (seen if in_view else unseen).append(float(sig["pamp"]))
    mean = lambda v: sum(v) / len(v) if v else float("nan")
    print(f"{a.run}: in view {mean(seen):.2f} ({len(seen)} cycles), "
          f"not in view {mean(unseen):.2f} ({len(unseen)} cycles)")


if __name__ == "__main__":
    main()
