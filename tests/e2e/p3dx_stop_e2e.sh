#!/usr/bin/env bash
# End to end: how a device: p3dx run ends, against `dcabot serve`.
# Usage: tests/e2e/p3dx_stop_e2e.sh PATH/TO/dcabot
#  1. a connection that never sends a byte is closed after 5 s (the only client
#     slot is free again);
#  2. 20 short runs: each exits 0, and the server processed ENABLE 0 and CLOSE
#     in every one of the 20 sessions (its per-session and final counts);
#  3. SIGTERM during a run: it ends within 3 s, fails (no run.done; its
#     recording and error.txt stay, and replay --partial reads them) with the
#     signal named, and the server processed ENABLE 0 and CLOSE;
#  4. `serve --no-laser`: the run fails (exit 1) with the silent-laser message,
#     having stopped the robot; an unknown p3dx.model is bad input (exit 2).
set -euo pipefail

dcabot=$(realpath "${1:?usage: p3dx_stop_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-e2e-stop.XXXXXX")
e2e_name=p3dx_stop_e2e
sessions=${P3DX_STOP_SESSIONS:-20}
# shellcheck source=e2e_lib.sh
. "$(dirname "$0")/e2e_lib.sh"

start_serve serve --camera-port -1
main_pid=$serve_pid
step "serve pid $main_pid, ARCOS on $arcos_port"

# --- 1. a silent connection holds the slot for 5 s, not for ever -----------
exec 3<>"/dev/tcp/127.0.0.1/$arcos_port"
opened=$SECONDS
set +e
timeout 10 cat <&3 >"$work/silent.bin" 2>/dev/null
silent_status=$?
set -e
exec 3<&-
held_s=$((SECONDS - opened))
[ "$silent_status" -ne 124 ] || fail "a silent connection was still open after 10 s"
[ "$held_s" -ge 4 ] && [ "$held_s" -le 7 ] || fail "a silent connection was closed after ${held_s} s, not 5"
wait_for "grep -q '^session 1: .*ended: no sync within 5.0 s' '$work/serve.out'" 5 ||
  fail "the server did not report the sync timeout"
step "a silent connection was closed after about ${held_s} s"

# --- 2. short runs: every stop sequence arrives ------------------------------
p3dx_yaml "$work/short.yaml" 0.5 "$arcos_port"
for i in $(seq 1 "$sessions"); do
  "$dcabot" run "$work/short.yaml" --out "$work/short$i" >"$work/short.out" 2>"$work/short.err" ||
    fail "short run $i exited with $?"
done
wait_for "grep -q '^session $((sessions + 1)):' '$work/serve.out'" 5 || fail "sessions not all ended"
for s in $(seq 2 $((sessions + 1))); do
  enable0=$(session_processed "$work/serve.out" "$s" ENABLE0)
  close=$(session_processed "$work/serve.out" "$s" CLOSE)
  [ "$enable0" -eq 1 ] && [ "$close" -eq 1 ] ||
    fail "session $s: ENABLE 0 processed $enable0 times, CLOSE $close times"
done
grep -q "^p3dx: stopped (the run ended): STOP, VEL 0, RVEL 0, ENABLE 0 (motors off in the robot's SIP" \
  "$work/short.err" || fail "the run's log does not show the confirmed stop"
step "$sessions short runs: ENABLE 0 and CLOSE processed in each session"

# --- 3. SIGTERM mid-run ------------------------------------------------------
p3dx_yaml "$work/long.yaml" 60 "$arcos_port"
"$dcabot" run "$work/long.yaml" --out "$work/killed" >"$work/killed.out" 2>"$work/killed.err" &
run_pid=$!
wait_for "grep -q '^p3dx: motors on' '$work/killed.err'" 20 || fail "the long run never started"
sleep 2
kill -TERM "$run_pid"
signalled=$SECONDS
set +e
timeout 10 tail --pid="$run_pid" -f /dev/null
wait "$run_pid"
killed_status=$?
set -e
run_pid=""
[ $((SECONDS - signalled)) -le 3 ] || fail "the run took $((SECONDS - signalled)) s to end after SIGTERM"
[ "$killed_status" -ne 0 ] || fail "a run stopped by SIGTERM exited 0"
grep -q "stopped by SIGTERM at" "$work/killed.err" || fail "the run's error does not name SIGTERM"
[ ! -e "$work/killed/run.done" ] || fail "a run stopped by SIGTERM wrote run.done"
[ -s "$work/killed/stream.bin" ] && [ -s "$work/killed/error.txt" ] ||
  fail "the killed real-robot run kept no stream.bin or error.txt"
"$dcabot" replay "$work/killed" --partial --out "$work/killed_replay" >"$work/killed_replay.out" \
  2>"$work/killed_replay.err" || fail "replay --partial of the killed run failed: $(tail -n 3 "$work/killed_replay.err")"
grep -qx "partial: true" "$work/killed_replay/run.partial" ||
  fail "replay --partial of the killed run did not write run.partial"
killed_session=$((sessions + 2))
wait_for "grep -q '^session $killed_session:' '$work/serve.out'" 5 || fail "the killed session did not end"
[ "$(session_processed "$work/serve.out" "$killed_session" ENABLE0)" -eq 1 ] &&
  [ "$(session_processed "$work/serve.out" "$killed_session" CLOSE)" -eq 1 ] ||
  fail "after SIGTERM the server did not process ENABLE 0 and CLOSE"
step "SIGTERM: exit $killed_status within 3 s, $(grep -o 'stopped by SIGTERM at [0-9.]* s' "$work/killed.err")"

stop_serve "$main_pid" serve
served=$(grep '^served:' "$work/serve.out")
for name in ENABLE0 CLOSE; do
  total=$(echo "$served" | awk -v name="$name" '{ for (i = 1; i < NF; i++) if ($i == name) print $(i + 1) }')
  [ "$total" = $((sessions + 1)) ] || fail "final count of $name is '$total', not $((sessions + 1))"
done
echo "$served" | grep -q "sync_timeouts 1 " || fail "the final counters miss the sync timeout"
step "$served"

# --- 4. a laser that never answers; an unknown model -------------------------
start_serve silent --camera-port -1 --no-laser
silent_pid=$serve_pid
p3dx_yaml "$work/nolaser.yaml" 30 "$arcos_port"
set +e
"$dcabot" run "$work/nolaser.yaml" --out "$work/nolaser" >"$work/nolaser.out" 2>"$work/nolaser.err"
nolaser_status=$?
set -e
[ "$nolaser_status" -eq 1 ] || fail "the run without a laser exited with $nolaser_status, not 1"
expected="dcabot: failed: laser: no scan for 2.0 s after the laser was requested over the ARCOS link (commands 35-38); is the simulator running with --no-srisim-laser-compat (AMRISim) or --no-laser (dcabot serve)?"
grep -qxF "$expected" "$work/nolaser.err" || fail "the silent-laser message is missing"
[ ! -e "$work/nolaser/run.done" ] || fail "the run without a laser wrote run.done"
wait_for "grep -q '^session 1:' '$work/silent.out'" 5 || fail "the no-laser session did not end"
[ "$(session_processed "$work/silent.out" 1 ENABLE0)" -eq 1 ] || fail "no ENABLE 0 after the silent laser"
step "no laser: exit 1, $(grep -o 'laser: no scan for [0-9.]* s' "$work/nolaser.err")"
stop_serve "$silent_pid" silent

sed 's|^  camera: ""|  camera: ""\n  model: p3dz|' "$work/nolaser.yaml" >"$work/badmodel.yaml"
set +e
"$dcabot" run "$work/badmodel.yaml" --out "$work/badmodel" >"$work/badmodel.out" 2>"$work/badmodel.err"
badmodel_status=$?
set -e
[ "$badmodel_status" -eq 2 ] || fail "an unknown p3dx.model exited with $badmodel_status, not 2"
grep -q "p3dx.model: unknown robot model 'p3dz' (known: auto, p3dx, p3dx-sh," "$work/badmodel.err" ||
  fail "the unknown-model message is missing"
step "unknown model: exit 2"
step "PASS"
