#!/usr/bin/env bash
# End to end: `dcabot video` from the command line (issue 27). Usage:
#   tests/e2e/video_e2e.sh PATH/TO/dcabot
#  1. a folder that is not a run, and bad --from, --to, --size: exit 2, naming it;
#  2. a 5 s run drawn at the defaults: RUN.mp4 beside the folder, 50 frames,
#     every re-rendered frame's pink area equal to the recorded one, exit 0;
#  3. --png-every: the stills beside the MP4.
# About 10 s.
set -euo pipefail

dcabot=$(realpath "${1:?usage: video_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-video-e2e.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "video_e2e: FAIL: $*" >&2; exit 1; }

# refused EXPECTED_TEXT ARGS...: exit status 2 and EXPECTED_TEXT on stderr.
refused() {
  local text=$1 status=0
  shift
  "$dcabot" video "$@" >"$work/out.txt" 2>"$work/err.txt" || status=$?
  [ "$status" -eq 2 ] || fail "video $*: exit $status, expected 2 ($(cat "$work/err.txt"))"
  grep -qF -- "$text" "$work/err.txt" || fail "video $*: no '$text' in: $(cat "$work/err.txt")"
}

mkdir "$work/empty"
refused "$work/empty: not a run folder" "$work/empty"
refused "$work/missing: not a folder" "$work/missing"

"$dcabot" run "$root/experiments.yaml" --median 30 --run 0 --duration 5 --out "$work/run" >/dev/null
refused "--from 9" "$work/run" --from 9
refused "--to 2" "$work/run" --from 3 --to 2
refused "--size 640x361" "$work/run" --size 640x361
refused "--size big" "$work/run" --size big

"$dcabot" video "$work/run" --size 640x360 --png-every 25 >"$work/out.txt" 2>"$work/err.txt" ||
  fail "video: exit $? ($(cat "$work/err.txt"))"
[ -s "$work/run.mp4" ] || fail "no run.mp4 beside the run folder"
grep -q "run.mp4: 50 frames, H.264, 640x360, 2 PNG stills" "$work/out.txt" ||
  fail "unexpected summary: $(cat "$work/out.txt")"
grep -q "recorded area_px in 50 of 50 checked frames" "$work/out.txt" ||
  fail "re-render check: $(cat "$work/out.txt")"
[ -s "$work/run_000000.png" ] && [ -s "$work/run_000025.png" ] || fail "stills missing"
echo "video_e2e: ok"
