#!/usr/bin/env bash
# End to end: `dcabot export --rosbag` read by a reader nobody here wrote, ROS's
# own Python implementation (Debian's python3-rosbag): `rosbag info` and
# rosbag_read.py, which reads every message and checks the counts, for a 5 s
# run with --record-sensors and a 2 s run without; and the command's own rules:
# what a run lacks named on stderr, no bag replaced without --force, exit 2 for a
# folder that is not a run, the same bytes from two exports. About 7 s.
# Skipped (exit 77) when dcabot was built without ROS 1's bag library or
# python3-rosbag is not installed; CI installs both (scripts/install-deps.sh --tests).
# Usage: tests/e2e/rosbag_e2e.sh PATH/TO/dcabot
set -euo pipefail

dcabot=$(realpath "${1:?usage: rosbag_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-rosbag-e2e.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "rosbag_e2e: FAIL: $*" >&2; exit 1; }
skip() { echo "rosbag_e2e: SKIPPED: $*"; exit 77; }

"$dcabot" run "$root/experiments.yaml" --duration 5 --record-sensors --out "$work/sensors" >/dev/null
"$dcabot" run "$root/experiments.yaml" --duration 2 --out "$work/stream" >/dev/null
status=0
"$dcabot" export "$work/sensors" --rosbag "$work/sensors.bag" >"$work/export.out" 2>"$work/export.err" ||
  status=$?
if [ "$status" -eq 2 ] && grep -q "apt-get install" "$work/export.err"; then
  skip "this dcabot was built without ROS 1's bag library: $(cat "$work/export.err")"
fi
[ "$status" -eq 0 ] || fail "export exit $status: $(cat "$work/export.err")"
[ ! -s "$work/export.err" ] || fail "export of a --record-sensors run complained: $(cat "$work/export.err")"
"$dcabot" export "$work/stream" --rosbag "$work/stream.bag" >/dev/null 2>"$work/stream.err" ||
  fail "export of a run without raw sensors failed"
grep -q -- "--record-sensors" "$work/stream.err" || fail "no word on stderr of the missing raw sensors"
"$dcabot" export "$work/stream" --rosbag "$work/stream.bag" >/dev/null 2>&1 &&
  fail "export replaced an existing bag without --force"
status=0
"$dcabot" export "$work" --rosbag "$work/none.bag" >/dev/null 2>"$work/none.err" || status=$?
[ "$status" -eq 2 ] && grep -q "not a run folder" "$work/none.err" ||
  fail "a folder that is not a run: exit $status, $(cat "$work/none.err")"
[ ! -e "$work/none.bag" ] && [ ! -e "$work/none.bag.tmp" ] || fail "a refused export left a file"
# the same folder, the same bytes
"$dcabot" export "$work/sensors" --rosbag "$work/again.bag" >/dev/null
cmp -s "$work/sensors.bag" "$work/again.bag" || fail "two exports of one run differ"

rosbag_tool=$(command -v rosbag || true)
[ -n "$rosbag_tool" ] || skip "python3-rosbag is not installed (apt-get install python3-rosbag)"
# rosbag's own interpreter (Debian's /usr/bin/python3, whatever python3 is first on PATH)
python=$(head -n 1 "$rosbag_tool" | sed 's/^#! *//')
"$python" -c "import rosbag" 2>/dev/null || skip "python3-rosbag does not import with $python"

"$rosbag_tool" info "$work/sensors.bag" >"$work/info.out" || fail "rosbag info failed"
for topic in /scan /sonar /odom /ground_truth /tf /tf_static /camera/image/compressed \
  /dca/signals /dca/antigen_map; do
  grep -q "^ *\(topics: *\)\?$topic " "$work/info.out" || fail "rosbag info lists no $topic"
done
# simulated time: the run's last cycle at 5 s (the first sonar echo at 0.04 s starts it)
grep -q "^end: .*(5.00)$" "$work/info.out" || fail "rosbag info: $(grep '^end' "$work/info.out")"
"$python" "$root/tests/e2e/rosbag_read.py" "$work/sensors.bag" 5 1 >/dev/null ||
  fail "python3-rosbag's reader disagrees with the 5 s run's bag"
"$python" "$root/tests/e2e/rosbag_read.py" "$work/stream.bag" 2 0 >/dev/null ||
  fail "python3-rosbag's reader disagrees with the 2 s run's bag"
echo "rosbag_e2e: ok"
