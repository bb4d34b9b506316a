#!/usr/bin/env bash
# The security robot's worked study (README "A world that changes"): for each
# of scenarios/intruder.yaml and scenarios/moved_box.yaml, the model of normal
# (`dcabot train --normal`, 10 runs of 600 s of the scenario without its
# events, on training seeds), then studies/security_<name>.yaml (the medians
# x analysis.window x robot.pamp.source, 10 runs each) into OUT/<name>/.
# Usage: scripts/run-security.sh [OUT] [extra dcabot sweep args, e.g. -j 2]
# OUT defaults to results/security (where the study files expect the models).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
binary=${DCABOT:-$root/build/cli/dcabot}
out=${1:-results/security}
shift || true
cd "$root"
mkdir -p "$out"
out=$(cd "$out" && pwd)
echo "load before: $(uptime)" | tee "$out/time.txt"
for name in intruder moved_box; do
  start=$(date +%s.%N)
  "$binary" train --normal studies/security_$name.yaml --runs 10 --duration 600 \
    --runs-dir "$out/training_$name" --out "$out/normal_$name.yml" "$@" | tee -a "$out/time.txt"
  "$binary" sweep studies/security_$name.yaml --out "$out/$name" --progress lines \
    --set robot.pamp.model="$out/normal_$name.yml" "$@" >"$out/$name.log" 2>&1 ||
    { tail -20 "$out/$name.log"; exit 1; }
  printf '%s: %.1f s wall (training and study)\n' "$name" \
    "$(awk "BEGIN {print $(date +%s.%N) - $start}")" | tee -a "$out/time.txt"
done
echo "load after: $(uptime)" | tee -a "$out/time.txt"
