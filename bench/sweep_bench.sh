#!/usr/bin/env bash
# Times the full shipped sweep (experiments.yaml: 5 medians x 3 runs x 600 s)
# and prints its wall time and aggregate real-time factor. Usage:
#   bench/sweep_bench.sh [DCABOT] [-j N] [extra dcabot sweep args, e.g. --set sweep.pairing=paired]
# Repeat it (e.g. three times) on a quiet machine and quote the median.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dcabot=${1:-$root/build/cli/dcabot}
shift || true
out=$(mktemp -d /tmp/dcabot-sweep-bench.XXXXXX)
trap 'rm -rf "$out"' EXIT
cd "$root"
runs=$("$dcabot" sweep --help >/dev/null && python3 - <<'PY'
import re
text = open("experiments.yaml").read()
medians = re.search(r"medians:\s*\[([^\]]*)\]", text).group(1).split(",")
runs = int(re.search(r"runs_per_median:\s*(\d+)", text).group(1))
duration = float(re.search(r"duration_s:\s*([0-9.]+)", text).group(1))
print(len(medians) * runs, duration)
PY
)
read -r count duration <<<"$runs"
start=$(date +%s.%N)
"$dcabot" sweep experiments.yaml --out "$out" --no-figures --progress lines "$@" >/dev/null 2>"$out.log" ||
  { cat "$out.log"; exit 1; }
end=$(date +%s.%N)
python3 - "$start" "$end" "$count" "$duration" <<'PY'
import sys
start, end, count, duration = map(float, sys.argv[1:])
wall = end - start
print(f"sweep: {int(count)} runs x {duration:.0f} s simulated in {wall:.1f} s wall: "
      f"{count * duration / wall:.0f}x real time in aggregate")
PY
rm -f "$out.log"
