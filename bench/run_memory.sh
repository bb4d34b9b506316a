#!/usr/bin/env bash
# Peak memory and time of one simulated run against its duration: a run keeps
# O(antigen types + cells) in memory and streams everything per cycle to disk,
# so its peak RSS must not grow with the duration. Usage:
#   bench/run_memory.sh [DCABOT] [DURATION_S ...]     (default: 600 10800, i.e. 10 min and 3 h)
# Prints, per duration: wall and CPU seconds, peak RSS (GNU time's "Maximum
# resident set size") and the size of the run folder. Run it on a quiet machine;
# give the old binary as DCABOT to compare.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dcabot=$(realpath "${1:-$root/build/cli/dcabot}")
shift || true
durations=("$@")
[ ${#durations[@]} -gt 0 ] || durations=(600 10800)
[ -x /usr/bin/time ] || { echo "run_memory: needs GNU time (apt-get install time)" >&2; exit 1; }
out=$(mktemp -d /tmp/dcabot-run-memory.XXXXXX)
trap 'rm -rf "$out"' EXIT
cd "$root"
printf '%-10s %10s %10s %14s %12s\n' duration_s wall_s cpu_s peak_rss_MB folder_MB
for d in "${durations[@]}"; do
  rm -rf "$out/run"
  /usr/bin/time -v -o "$out/time.txt" "$dcabot" run experiments.yaml --median 30 --run 0 \
    --duration "$d" --out "$out/run" >/dev/null
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$out/time.txt" |
    awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; print s }')
  user=$(sed -n 's/.*User time (seconds): //p' "$out/time.txt")
  sys=$(sed -n 's/.*System time (seconds): //p' "$out/time.txt")
  rss_kb=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$out/time.txt")
  folder_kb=$(du -sk "$out/run" | cut -f1)
  awk -v d="$d" -v w="$wall" -v u="$user" -v s="$sys" -v r="$rss_kb" -v f="$folder_kb" \
    'BEGIN { printf "%-10s %10.1f %10.1f %14.1f %12.1f\n", d, w, u + s, r / 1024, f / 1024 }'
done
