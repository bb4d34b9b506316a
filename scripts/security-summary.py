#!/usr/bin/env python3
"""The security study's tables (README "The security robot: a worked study").

Usage: scripts/security-summary.py OUT/intruder [EVENT]  (EVENT: the events.csv
row to tabulate, default 0). Prints, per cell, the event's detection latency
(latency.csv), the final FP and FN (summary.csv) and, per epoch, FP and FN
(epochs.csv), each with its 95% interval, as Markdown."""
import sys

from study_tables import interval, rows


def cell_of(row, factors):
    return tuple(row[f] for f in factors)


def main():
    top = sys.argv[1]
    event = sys.argv[2] if len(sys.argv) > 2 else "0"
    summary = rows(f"{top}/summary.csv")
    factors = [k for k in summary[0].keys() if k != "runs" and not k.startswith(
        ("final_", "avg_", "area_", "types_", "anomalous_"))]
    latency = {cell_of(r, factors): r for r in rows(f"{top}/latency.csv") if r["event"] == event}
    print("| " + " | ".join(factors) + " | detected | latency (s) | final FP | final FN |")
    print("|" + "---|" * (len(factors) + 4))
    for s in summary:
        key = cell_of(s, factors)
        lat = latency.get(key)
        detected = f"{lat['detected']} of {lat['runs']}" if lat else "-"
        lat_text = interval(lat["latency_mean_s"], lat["latency_ci_low_s"],
                            lat["latency_ci_high_s"], 1) if lat else "-"
        fp = interval(s["final_fp_mean"], s["final_fp_ci_low"], s["final_fp_ci_high"], 3)
        fn = interval(s["final_fn_mean"], s["final_fn_ci_low"], s["final_fn_ci_high"], 3)
        print("| " + " | ".join(key) + f" | {detected} | {lat_text} | {fp} | {fn} |")
    print()
    epochs = rows(f"{top}/epochs.csv")
    print("| " + " | ".join(factors) + " | epoch | FP | FN |")
    print("|" + "---|" * (len(factors) + 3))
    by_cell = {}
    for r in epochs:
        by_cell.setdefault(cell_of(r, factors) + (r["epoch"], r["start_s"], r["end_s"]), {})[
            r["metric"]] = r
    for key, pair in by_cell.items():
        cell, (epoch, start, end) = key[:-3], key[-3:]
        fp, fn = pair["fp"], pair["fn"]
        print("| " + " | ".join(cell) + f" | {epoch}: {float(start):.0f}-{float(end):.0f} s | "
              + interval(fp["mean"], fp["ci_low"], fp["ci_high"], 3) + " | "
              + interval(fn["mean"], fn["ci_low"], fn["ci_high"], 3) + " |")


if __name__ == "__main__":
    main()
