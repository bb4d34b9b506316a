#!/usr/bin/env bash
# The fidelity study (README "Why our Figure 4 differs from the paper's"):
# every studies/fidelity*.yaml, one sweep each, into OUT/<name>/, timed as a
# whole (/usr/bin/time -v per part, and the load before and after). Usage:
#   [PARTS="fidelity fidelity_pen4m ..."] scripts/run-fidelity.sh [OUT] [extra dcabot sweep args,
#   e.g. -j 2 --set study.runs=6]
# OUT defaults to results/fidelity; PARTS to every studies/fidelity*.yaml. Each part's claims.csv, comparisons.csv
# and report.md hold its results; scripts/fidelity-summary.py OUT gathers them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
binary=${DCABOT:-$root/build/cli/dcabot}
out=${1:-results/fidelity}
shift || true
cd "$root"
mkdir -p "$out"
echo "load before: $(uptime)" | tee "$out/time.txt"
start=$(date +%s.%N)
parts=${PARTS:-$(cd studies && ls fidelity*.yaml | sed 's/\.yaml$//')}
for name in $parts; do
  file=studies/$name.yaml
  part_start=$(date +%s.%N)
  /usr/bin/time -v -o "$out/$name.time" "$binary" sweep "$file" --out "$out/$name" \
    --progress lines "$@" >"$out/$name.log" 2>&1 || { tail -20 "$out/$name.log"; exit 1; }
  part_end=$(date +%s.%N)
  printf '%s: %.1f s wall, max RSS %s kB\n' "$name" "$(awk "BEGIN {print $part_end - $part_start}")" \
    "$(awk '/Maximum resident/ {print $NF}' "$out/$name.time")" | tee -a "$out/time.txt"
done
end=$(date +%s.%N)
printf 'total: %.1f s wall\n' "$(awk "BEGIN {print $end - $start}")" | tee -a "$out/time.txt"
echo "load after: $(uptime)" | tee -a "$out/time.txt"
