#!/usr/bin/env bash
# The study benchmark (issue 15): the paper's five medians x RUNS runs (default
# 30) x 600 s, once under the automatic planner (one simulation per run index,
# the other medians replayed) and once with pairing independent (every run
# simulated), in the same invocation. Prints for each the wall time,
# simulated seconds per wall second and the maximum resident set size
# (/usr/bin/time -v), then the ratio of the wall times. Usage:
#   bench/study_bench.sh [BINARY] [extra dcabot sweep args, e.g. -j 2 --duration 60]
# The load (uptime) is printed before and after: quote figures from a quiet machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
binary=${1:-$root/build/cli/dcabot}
shift || true
runs=${RUNS:-30}
work=$(mktemp -d /tmp/dcabot-study-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$root"
"$binary" sweep --help >/dev/null
duration=600
args=("$@")
for ((i = 0; i + 1 < ${#args[@]}; i++)); do  # --duration S shortens every run
  if [[ ${args[i]} == --duration ]]; then duration=${args[i + 1]}; fi
done

# study NAME PAIRING: one timed study into $work/NAME; wall seconds and max RSS into $work/NAME.*
study() {
  local name=$1 pairing=$2
  /usr/bin/time -v -o "$work/$name.time" "$binary" sweep experiments.yaml --out "$work/$name" \
    --no-figures --progress lines --set "study.runs=$runs" --set "sweep.pairing=$pairing" \
    "${args[@]}" >/dev/null 2>"$work/$name.log" || { cat "$work/$name.log"; exit 1; }
}

echo "load before: $(uptime)"
study auto auto
study independent independent
echo "load after:  $(uptime)"
python3 - "$work" "$runs" "$duration" <<'PY'
import re, sys
work, runs, duration = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
count = 5 * runs
wall = {}
for name in ("auto", "independent"):
    text = open(f"{work}/{name}.time").read()
    h, m, s = (["0"] + re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", text).group(1).split(":"))[-3:]
    wall[name] = int(h) * 3600 + int(m) * 60 + float(s)
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1))
    log = open(f"{work}/{name}.log").read()
    sims, replays = log.count("(simulated)"), log.count("(replayed)")
    print(f"{name}: {count} runs x {duration:.0f} s in {wall[name]:.1f} s wall, "
          f"{count * duration / wall[name]:.0f} simulated s per wall s, {sims} simulated, "
          f"{replays} replayed, max RSS {rss / 1024:.0f} MiB")
print(f"auto is {wall['independent'] / wall['auto']:.2f}x faster than independent")
PY
