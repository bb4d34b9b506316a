#!/usr/bin/env bash
# The fleet's cost ratio (issue 25): `dcabot run` of bench/fleet1.yaml (one robot)
# and bench/fleet4.yaml (four), patrol.yaml's settings, for DURATION_S simulated
# seconds, REPS times each, interleaved so both see the same machine load.
# Prints each run's wall and user+sys CPU seconds, then the medians and the
# 4-robot / 1-robot ratios. Usage: bench/fleet_ratio.sh [BUILD_DIR] [DURATION_S] [REPS]
# Extra `--set` overrides for both sides go in FLEET_SET (e.g. "sim.fleet_threads=2").
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
duration_s=${2:-600}
reps=${3:-3}
dcabot=$build/cli/dcabot
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
sets=(--set "experiment.duration_s=$duration_s")
for s in ${FLEET_SET:-}; do sets+=(--set "$s"); done

# One run: prints "wall_s user_s sys_s".
measure() {
  local yaml=$1 dir=$2
  /usr/bin/time -f '%e %U %S' -o "$out/time" "$dcabot" run "$yaml" "${sets[@]}" --out "$dir" \
    --force >/dev/null 2>"$out/err" || { cat "$out/err" >&2; exit 1; }
  cat "$out/time"
}
median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }

: >"$out/1.txt"
: >"$out/4.txt"
for ((r = 1; r <= reps; ++r)); do
  for n in 1 4; do
    t=$(measure "$here/fleet$n.yaml" "$out/run$n")
    echo "$t" >>"$out/$n.txt"
    echo "rep $r, $n robot(s): wall $(cut -d' ' -f1 <<<"$t") s, user $(cut -d' ' -f2 <<<"$t") s, sys $(cut -d' ' -f3 <<<"$t") s"
  done
done
for n in 1 4; do
  wall[$n]=$(awk '{print $1}' "$out/$n.txt" | median)
  user[$n]=$(awk '{print $2}' "$out/$n.txt" | median)
  cpu[$n]=$(awk '{print $2 + $3}' "$out/$n.txt" | median)
done
echo "median of $reps, ${duration_s} s runs:"
echo "  1 robot:  wall ${wall[1]} s, user ${user[1]} s, user+sys ${cpu[1]} s"
echo "  4 robots: wall ${wall[4]} s, user ${user[4]} s, user+sys ${cpu[4]} s"
awk -v w1="${wall[1]}" -v w4="${wall[4]}" -v u1="${user[1]}" -v u4="${user[4]}" \
  -v c1="${cpu[1]}" -v c4="${cpu[4]}" \
  'BEGIN {printf "  ratio: wall %.2fx, user CPU %.2fx, user+sys CPU %.2fx\n", w4 / w1, u4 / u1, c4 / c1}'
