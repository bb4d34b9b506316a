#!/usr/bin/env bash
# How long `dcabot video` takes on a 600 s run at --speed 10 (issue 27's
# target: under a minute on 2 cores). Makes the run once (median 30, run 0),
# then renders its video REPEAT times and prints each wall and CPU time and
# the median wall time. Usage:
#   bench/video_bench.sh [DCABOT [REPEAT [EXTRA VIDEO OPTIONS...]]]   (default: build/cli/dcabot 3)
# Run it on a quiet machine; the load average is printed beside the figures.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dcabot=$(realpath "${1:-$root/build/cli/dcabot}")
repeat=${2:-3}
shift 2 || shift $# || true
[ -x /usr/bin/time ] || { echo "video_bench: needs GNU time (apt-get install time)" >&2; exit 1; }
out=${DCABOT_VIDEO_BENCH_DIR:-/tmp/dcabot-video-bench}
cd "$root"
if [ ! -f "$out/run/run.done" ]; then
  rm -rf "$out/run"
  "$dcabot" run experiments.yaml --median 30 --run 0 --out "$out/run" >/dev/null
fi
walls=()
for i in $(seq 1 "$repeat"); do
  rm -f "$out/run.mp4"
  /usr/bin/time -f '%e %U %S' -o "$out/time.txt" \
    "$dcabot" video "$out/run" --out "$out/run.mp4" --speed 10 "$@" >"$out/video.txt"
  read -r wall user sys <"$out/time.txt"
  walls+=("$wall")
  echo "video $i: ${wall} s wall, ${user} s user + ${sys} s sys; load $(cut -d' ' -f1-3 /proc/loadavg)"
done
cat "$out/video.txt"
printf '%s\n' "${walls[@]}" | sort -n | awk '{ a[NR] = $1 } END {
  m = NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2
  printf "median wall over %d videos of a 600 s run at --speed 10: %.1f s\n", NR, m }'
