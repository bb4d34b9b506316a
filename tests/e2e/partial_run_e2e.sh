#!/usr/bin/env bash
# End to end: a simulated run that does not reach its end keeps what it
# recorded, and `dcabot replay --partial` turns that into the run's files.
# Usage: tests/e2e/partial_run_e2e.sh PATH/TO/dcabot
#  0. a run whose training image is missing exits 2 and creates no folder;
#  1. `dcabot run` (600 s) is sent SIGTERM after some 20 s of simulated time:
#     exit 1, error.txt, no run.done, every file under its final name;
#  2. replay without --partial is refused (exit 2); with --partial it writes the
#     cycles recorded, row for row the run's, marked run.partial (partial: true);
#  3. one flipped byte in a block of stream.bin is refused, naming its byte offset;
#  4. a run killed with SIGKILL leaves NAME.part files; replay --partial reads
#     stream.bin.part up to its last whole block.
set -euo pipefail

dcabot=$(realpath "${1:?usage: partial_run_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-partial-e2e.XXXXXX")
run_pid=""
cleanup() {
  if [ -n "$run_pid" ] && kill -0 "$run_pid" 2>/dev/null; then kill -KILL "$run_pid" || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "partial_run_e2e: FAIL: $*" >&2
  for f in run.err replay.err; do [ -s "$work/$f" ] && tail -n 5 "$work/$f" >&2; done
  exit 1
}
step() { echo "partial_run_e2e: [${SECONDS}s] $*"; }

# Waits (up to 120 s) until FILE holds at least BYTES bytes.
wait_for_size() {
  local deadline=$((SECONDS + 120))
  until [ -f "$1" ] && [ "$(stat -c %s "$1")" -ge "$2" ]; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    kill -0 "$run_pid" 2>/dev/null || return 1
    sleep 0.1
  done
}
# Starts a 600 s run into $1 and waits for about 20 s of its stream (a block
# of 10 records, 1304 bytes, per simulated second).
start_run() {
  "$dcabot" run "$root/experiments.yaml" --median 30 --run 0 --out "$1" \
    >"$work/run.out" 2>"$work/run.err" &
  run_pid=$!
  wait_for_size "$1/stream.bin.part" 27000 || fail "the run did not record 20 s"
}
# Replays $1 into $2 with the remaining arguments; prints the exit status.
replay_status() {
  local run=$1 out=$2
  shift 2
  set +e
  "$dcabot" replay "$run" --out "$out" "$@" >"$work/replay.out" 2>"$work/replay.err"
  echo $?
  set -e
}

# --- 0. a bad training image leaves no folder -----------------------------
set +e
"$dcabot" run "$root/experiments.yaml" --set robot.vision.training_image=/nonexistent/pink.png \
  --out "$work/never" >/dev/null 2>"$work/run.err"
status=$?
set -e
[ "$status" -eq 2 ] || fail "a missing training image gave exit $status (expected 2)"
[ ! -e "$work/never" ] || fail "a missing training image left an output folder"

# --- 1. SIGTERM ----------------------------------------------------------
start_run "$work/run"
kill -TERM "$run_pid"
set +e
wait "$run_pid"
status=$?
set -e
run_pid=""
[ "$status" -eq 1 ] || fail "dcabot run exited with $status after SIGTERM (expected 1)"
[ ! -e "$work/run/run.done" ] || fail "a stopped run wrote run.done"
grep -q "stopped by a signal" "$work/run/error.txt" || fail "error.txt does not say why"
! ls "$work/run" | grep -q '\.part' || fail "NAME.part files left after a handled stop"
for f in config.yaml signals.csv trajectory.csv presentations.csv mcav.csv stream.bin; do
  [ -s "$work/run/$f" ] || fail "the stopped run has no $f"
done
cycles=$(sed -n 's/^recorded \([0-9]*\) of 6000 cycles.*/\1/p' "$work/run/error.txt")
[ -n "$cycles" ] && [ "$cycles" -ge 200 ] || fail "error.txt names no recorded cycle count"
[ $(($(wc -l <"$work/run/signals.csv") - 1)) -eq "$cycles" ] ||
  fail "signals.csv does not hold the $cycles recorded cycles"
step "SIGTERM: exit 1, $cycles cycles recorded, error.txt: $(head -n 1 "$work/run/error.txt")"

# --- 2. replay --partial ----------------------------------------------------
[ "$(replay_status "$work/run" "$work/refused")" -eq 2 ] || fail "replay without --partial ran"
grep -q -- "--partial" "$work/replay.err" || fail "the refusal does not point at --partial"
[ "$(replay_status "$work/run" "$work/partial" --partial)" -eq 0 ] || fail "replay --partial failed"
grep -qx "partial: true" "$work/partial/run.partial" || fail "run.partial does not say partial: true"
[ ! -e "$work/partial/run.done" ] || fail "a partial replay wrote run.done"
cmp -s "$work/partial/signals.csv" "$work/run/signals.csv" ||
  fail "the partial replay's signals.csv differs from the run's"
recorded_s=$(sed -n 's/^recorded_s: \([0-9]*\)\..*/\1/p' "$work/partial/run.partial")
[ $(($(wc -l <"$work/partial/fpfn.csv") - 1)) -eq "$recorded_s" ] ||
  fail "fpfn.csv does not have one row per whole recorded second ($recorded_s)"
[ $(($(wc -l <"$work/partial/presentations.csv") - 1)) -gt 0 ] || fail "no presentations"
step "replay --partial: $(cat "$work/replay.out")"

# --- 3. a damaged block ----------------------------------------------------
cp -r "$work/run" "$work/damaged"
header_bytes=$(od -An -tu4 -j12 -N4 "$work/damaged/stream.bin" | tr -d ' ')
block=$((16 + header_bytes + 8 + 3 * (16 + 10 * 128 + 8)))  # the fourth block (4th second)
printf '\x7f' | dd of="$work/damaged/stream.bin" bs=1 seek=$((block + 16 + 40)) conv=notrunc \
  status=none
[ "$(replay_status "$work/damaged" "$work/damaged_out" --partial)" -eq 2 ] ||
  fail "a damaged block was replayed"
grep -q "stream.bin: byte $block: block checksum mismatch" "$work/replay.err" ||
  fail "the refusal does not name byte $block: $(cat "$work/replay.err")"
step "damaged block refused: $(cat "$work/replay.err")"

# --- 4. SIGKILL ------------------------------------------------------------
start_run "$work/killed"
kill -KILL "$run_pid"
wait "$run_pid" 2>/dev/null || true
run_pid=""
[ -f "$work/killed/stream.bin.part" ] || fail "no stream.bin.part after SIGKILL"
[ ! -e "$work/killed/run.done" ] || fail "a killed run has run.done"
[ "$(replay_status "$work/killed" "$work/killed_out" --partial)" -eq 0 ] ||
  fail "replay --partial of a killed run failed: $(cat "$work/replay.err")"
killed_cycles=$(sed -n 's/^cycles: //p' "$work/killed_out/run.partial")
[ $((killed_cycles % 10)) -eq 0 ] && [ "$killed_cycles" -ge 200 ] ||
  fail "a killed run replayed $killed_cycles cycles (expected whole one-second blocks)"
# The same seeds: the rows both runs recorded are the same rows.
common=$((killed_cycles < cycles ? killed_cycles : cycles))
cmp -s <(head -n $((common + 1)) "$work/run/signals.csv") \
  <(head -n $((common + 1)) "$work/killed_out/signals.csv") ||
  fail "the killed run's replay differs from the stopped run in their first $common cycles"
step "SIGKILL: replay --partial read $killed_cycles cycles of stream.bin.part"
step "PASS"
