#!/usr/bin/env bash
# The patrol's worked study (README "Several robots: a patrol that shares what
# it learns"): studies/patrol_pen.yaml (the paper's pen) and
# studies/patrol_large.yaml (a 5 m x 4 m pen), each 1, 2 and 4 robots x
# sharing x route, 3 runs of 600 s, into OUT/pen and OUT/large, then the
# tables of scripts/patrol-summary.py into OUT/summary.md.
# Usage: scripts/run-patrol.sh [OUT] [extra dcabot sweep args, e.g. -j 2]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
binary=${DCABOT:-$root/build/cli/dcabot}
out=${1:-results/patrol_study}
shift || true
cd "$root"
mkdir -p "$out"
out=$(cd "$out" && pwd)
echo "load before: $(uptime)" | tee "$out/time.txt"
: >"$out/summary.md"
for pen in pen large; do
  start=$(date +%s.%N)
  "$binary" sweep studies/patrol_$pen.yaml --out "$out/$pen" --progress lines "$@" \
    >"$out/$pen.log" 2>&1 || { tail -20 "$out/$pen.log"; exit 1; }
  printf '%s: %.1f s wall\n' "$pen" "$(awk "BEGIN {print $(date +%s.%N) - $start}")" |
    tee -a "$out/time.txt"
  { echo "### $pen"; echo; python3 scripts/patrol-summary.py "$out/$pen"; echo; } >>"$out/summary.md"
done
echo "load after: $(uptime)" | tee -a "$out/time.txt"
cat "$out/summary.md"
