#!/usr/bin/env python3
"""Gathers the fidelity study's parts (scripts/run-fidelity.sh OUT) into one
Markdown summary on stdout: per configuration (part and combination of its
other factors) the median's effect on the time-averaged and final FP rate
(M240 - M15 and M240 - M30, paired over the run indices: mean and Student-t
95% interval from comparisons.csv), the time-averaged FP per median
(summary.csv), and per statement of claims.csv its verdict and the chance
that three runs per median show it, and the closeness to the paper: the mean
of that chance over the eight statements of issue 22. Usage: scripts/fidelity-summary.py OUT"""
import csv
import os
import sys

KEY = "dca.migration.median"
# The eight statements of the issue (the compound ones where the paper joins two).
EIGHT = ["m240_highest_fp_below_016", "fp_start_below_014", "m30_best", "m15_worse_than_m30",
         "m120_lowest_fp_high_fn", "m60_lowest_fn_high_fp", "rates_rise", "less_rise_true_pose"]
SHORT = {
    "m240_highest_fp": "M240 top FP",
    "fp_start_below_014": "FP start<.14",
    "m30_best": "M30 best",
    "m15_worse_than_m30": "M15>M30",
    "m120_lowest_fp": "M120 low FP",
    "m60_lowest_fn": "M60 low FN",
    "rates_at_most_016": "all<=.16",
    "rates_rise": "rise",
    "less_rise_true_pose": "less rise true",
}


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def at_of(row, factors):
    return "; ".join(f"{k}={row[k]}" for k in factors if k != KEY)


BASELINE = ("fidelity", "robot.vision.pamp_scale=0.00326; analysis.truth_range_mm=1200")


def gather(out):
    """Per (part, at): the time-averaged FP per median, the M240 - M15 effects, the claims."""
    table = {}
    parts = sorted(d for d in os.listdir(out) if os.path.isfile(os.path.join(out, d, "claims.csv")))
    for part in parts:
        d = os.path.join(out, part)
        summary = rows(os.path.join(d, "summary.csv"))
        factors = [k for k in summary[0].keys() if k != "runs" and not k.startswith(
            ("final_", "avg_", "area_", "types_", "anomalous_"))]
        fp = {}
        for r in summary:
            fp.setdefault(at_of(r, factors), []).append(float(r["avg_fp_mean"]))
        effect = {}
        for r in rows(os.path.join(d, "comparisons.csv")):
            if r["factor"] == KEY and r["level_a"] == "15" and r["level_b"] == "240":
                # a - b = M15 - M240: negate for M240 - M15
                effect[(r["at"], r["metric"])] = (-float(r["mean_difference"]),
                                                  -float(r["ci_high"]), -float(r["ci_low"]))
        claims = {}
        for r in rows(os.path.join(d, "claims.csv")):
            claims[(r["at"], r["statement"])] = r
        for at, fps in fp.items():
            table[(part, at)] = (fps, {m: effect.get((at, m)) for m in ("avg_fp", "final_fp")},
                                 {s: claims.get((at, s)) for s in set(SHORT) | set(EIGHT)})
    return table


def main(out):
    table = gather(out)
    base = table.get(BASELINE, (None, {"avg_fp": None}, None))[1]["avg_fp"]
    print("| part | at | avg FP M15 .. M240 | M240 - M15 avg FP [95%] | change from baseline [~95%] | "
          "M240 - M15 final FP [95%] | " + " | ".join(SHORT.values()) + " | closeness |")
    print("|" + "---|" * (7 + len(SHORT)))
    for (part, at), (fps, effect, claims) in table.items():
        if True:
            def eff(metric):
                e = effect[metric]
                return f"{e[0]:+.3f} [{e[1]:+.3f}, {e[2]:+.3f}]" if e else "-"
            cells = []
            for s in SHORT:
                c = claims.get(s)
                if not c or c["verdict"] == "not applicable":
                    cells.append("-")
                    continue
                mark = {"holds": "yes", "refuted": "no", "undecided": "?"}[c["verdict"]]
                chance = f"{100 * float(c['chance_3_runs']):.0f}%" if c["chance_3_runs"] else "-"
                cells.append(f"{mark} {chance}")
            # closeness: the mean over the eight statements of the chance that 3 runs show it
            chances = [float(claims[s]["chance_3_runs"] or 0) for s in EIGHT if claims.get(s)]
            cells.append(f"{sum(chances) / len(chances):.3f}" if chances else "-")
            change = "-"
            e = effect["avg_fp"]
            if base and e:  # unpaired: half-widths added in quadrature (paired runs make it wider than need be)
                half = ((e[2] - e[1]) ** 2 + (base[2] - base[1]) ** 2) ** 0.5 / 2
                change = f"{e[0] - base[0]:+.3f} [{e[0] - base[0] - half:+.3f}, {e[0] - base[0] + half:+.3f}]"
            print(f"| {part} | {at or '-'} | " + " ".join(f"{v:.3f}" for v in fps)
                  + f" | {eff('avg_fp')} | {change} | {eff('final_fp')} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/fidelity")
