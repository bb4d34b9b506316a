#!/usr/bin/env bash
# Times the full shipped sweep (experiments.yaml: 5 medians x 3 runs x 600 s)
# and prints its wall time and aggregate real-time factor. Usage:
#   bench/sweep_bench.sh [NEW] [OLD] [extra dcabot sweep args, e.g. -j 2 --set sweep.pairing=paired]
# NEW defaults to build/cli/dcabot. Given a second binary OLD, both sweep the
# same experiment, alternately REPEAT times (default 1), and the script prints
# them side by side (median wall time of the repeats) and whether every CSV
# of every run folder came out byte-identical. The machine load (uptime) is
# printed before and after: quote medians from a quiet machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
new=${1:-$root/build/cli/dcabot}
shift || true
old=""
if [[ $# -gt 0 && -x $1 && ! -d $1 ]]; then
  old=$1
  shift
fi
repeat=${REPEAT:-1}
work=$(mktemp -d /tmp/dcabot-sweep-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$root"
"$new" sweep --help >/dev/null
read -r count duration < <(python3 - <<'PY'
import re
text = open("experiments.yaml").read()
medians = re.search(r"medians:\s*\[([^\]]*)\]", text).group(1).split(",")
runs = int(re.search(r"runs_per_median:\s*(\d+)", text).group(1))
duration = float(re.search(r"duration_s:\s*([0-9.]+)", text).group(1))
print(len(medians) * runs, duration)
PY
)
args=("$@")
for ((i = 0; i + 1 < ${#args[@]}; i++)); do  # --duration S shortens every run
  if [[ ${args[i]} == --duration ]]; then duration=${args[i + 1]}; fi
done

# sweep NAME BINARY REP: one timed sweep into $work/NAME, its wall seconds appended to $work/NAME.times
sweep() {
  local name=$1 binary=$2 out=$work/$1
  rm -rf "$out"
  local start end
  start=$(date +%s.%N)
  "$binary" sweep experiments.yaml --out "$out" --no-figures --progress lines "${@:3}" \
    >/dev/null 2>"$work/$name.log" || { cat "$work/$name.log"; exit 1; }
  end=$(date +%s.%N)
  python3 -c "print($end - $start)" >>"$work/$name.times"
}

echo "load before: $(uptime)"
for ((i = 0; i < repeat; i++)); do
  sweep new "$new" "$@"
  if [[ -n $old ]]; then sweep old "$old" "$@"; fi
done
echo "load after:  $(uptime)"

python3 - "$work" "$count" "$duration" "$new" "$old" <<'PY'
import statistics, sys
work, count, duration, new, old = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
rows = [("new", new)] + ([("old", old)] if old else [])
walls = {}
for name, binary in rows:
    times = [float(t) for t in open(f"{work}/{name}.times").read().split()]
    walls[name] = statistics.median(times)
    print(f"{name}: {int(count)} runs x {duration:.0f} s simulated in {walls[name]:.1f} s wall "
          f"(median of {len(times)}): {count * duration / walls[name]:.0f}x real time in aggregate  [{binary}]")
if old:
    print(f"new is {walls['old'] / walls['new']:.2f}x faster than old")
PY
if [[ -n $old ]]; then
  differing=0
  while IFS= read -r file; do
    rel=${file#"$work/new/"}
    cmp -s "$file" "$work/old/$rel" || { echo "differs: $rel"; differing=$((differing + 1)); }
  done < <(find "$work/new" -name '*.csv' | sort)
  total=$(find "$work/new" -name '*.csv' | wc -l)
  echo "CSV files byte-identical between new and old: $((total - differing)) of $total"
fi
