#!/usr/bin/env bash
# End to end: the real-robot code path (device: p3dx) against the simulator
# served over the P3-DX protocol. Usage: tests/e2e/p3dx_e2e.sh PATH/TO/dcabot
#  1. `dcabot serve` on free ports (it binds port 0 and prints the ports it got),
#     with a once-a-second log of the true pose and the served command;
#  2. the MJPEG camera stream delivers a JPEG frame;
#  3. `dcabot run` with device: p3dx for 20 s of wall time; meanwhile a second
#     ARCOS client is refused;
#  4. the run's files exist, antigen were presented, the laser and sonar came
#     over the link, the robot moved in the served world, and it stopped (and
#     stays stopped) once the client had gone;
#  5. SIGTERM stops the server cleanly (exit status 0).
set -euo pipefail

dcabot=$(realpath "${1:?usage: p3dx_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
duration_s=${P3DX_E2E_DURATION_S:-20}
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-e2e.XXXXXX")
server_pid=""
run_pid=""

cleanup() {
  for pid in $run_pid $server_pid; do
    if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid" 2>/dev/null || true; fi
  done
  rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "p3dx_e2e: FAIL: $*" >&2
  for f in serve.out serve.err run.out run.err serve_log.csv; do
    if [ -s "$work/$f" ]; then
      echo "--- $f (last lines)" >&2
      tail -n 15 "$work/$f" >&2
    fi
  done
  exit 1
}
step() { echo "p3dx_e2e: [${SECONDS}s] $*"; }

# Waits up to $2 seconds for the shell condition $1.
wait_for() {
  local deadline=$((SECONDS + $2))
  until eval "$1"; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.2
  done
}

# --- 1. the server -------------------------------------------------------
"$dcabot" serve --scenario "$root/scenarios/oates2007.yaml" --port 0 --camera-port 0 \
  --log "$work/serve_log.csv" >"$work/serve.out" 2>"$work/serve.err" &
server_pid=$!
wait_for 'grep -q "^camera:" "$work/serve.out"' 30 || fail "dcabot serve did not come up"
arcos_port=$(sed -n 's|^arcos: tcp://127.0.0.1:\([0-9]*\)$|\1|p' "$work/serve.out")
camera_port=$(sed -n 's|^camera: http://127.0.0.1:\([0-9]*\)/$|\1|p' "$work/serve.out")
[ -n "$arcos_port" ] && [ -n "$camera_port" ] || fail "no ports in the serve output"
step "serve pid $server_pid, ARCOS on $arcos_port, camera on $camera_port"

# --- 2. one second of the MJPEG stream -----------------------------------
exec 3<>"/dev/tcp/127.0.0.1/$camera_port"
printf 'GET /stream HTTP/1.0\r\n\r\n' >&3
timeout 1 cat <&3 >"$work/camera.bin" || true
exec 3<&-
grep -qa "multipart/x-mixed-replace" "$work/camera.bin" || fail "no MJPEG header"
grep -qa "Content-Type: image/jpeg" "$work/camera.bin" || fail "no JPEG part"
LC_ALL=C grep -qaP '^\xff\xd8\xff' "$work/camera.bin" || fail "no JPEG start of image"
step "MJPEG stream: $(grep -ca "Content-Type: image/jpeg" "$work/camera.bin") frame(s) in 1 s"

# --- 3. the run, device: p3dx ----------------------------------------------
cat >"$work/e2e.yaml" <<EOF
experiment:
  name: p3dx_e2e
  duration_s: $duration_s
  seed: 2007
  output: $work/results
scenario: $root/scenarios/oates2007.yaml
device: p3dx
p3dx:
  port: "tcp://127.0.0.1:$arcos_port"
  laser_port: ""
  camera: "http://127.0.0.1:$camera_port/"
EOF
"$dcabot" run "$work/e2e.yaml" --median 30 --run 0 --out "$work/run" \
  >"$work/run.out" 2>"$work/run.err" &
run_pid=$!
client_on='awk -F, "NR > 1 && \$9 == 1 { found = 1 } END { exit !found }" "$work/serve_log.csv"'
wait_for "$client_on" 30 || fail "the p3dx client never connected"

# A second client while the first is driving: closed at once, no handshake reply.
# (The write runs in a subshell: a SIGPIPE there must not end this script.)
exec 4<>"/dev/tcp/127.0.0.1/$arcos_port"
(printf '\xfa\xfb\x03\x00\x00\x00' >&4) 2>/dev/null || true
set +e
timeout 2 cat <&4 >"$work/second_client.bin" 2>/dev/null
second_status=$?
set -e
exec 4<&-
[ "$second_status" -ne 124 ] || fail "the second client was left open"
[ ! -s "$work/second_client.bin" ] || fail "the second client got a reply"

set +e
wait "$run_pid"
run_status=$?
set -e
run_pid=""
[ "$run_status" -eq 0 ] || fail "dcabot run exited with $run_status"
step "run: $(cat "$work/run.out")"

# --- 4. what the run wrote and what the served world saw -------------------
for f in config.yaml signals.csv trajectory.csv presentations.csv mcav.csv fpfn.csv run.done; do
  [ -s "$work/run/$f" ] || fail "run file $f missing or empty"
done
presentations=$(($(wc -l <"$work/run/presentations.csv") - 1))
[ "$presentations" -gt 0 ] || fail "no antigen presented"
# signals.csv: t_s,pamp,danger,safe,... (safe from the laser, danger from the sonar)
awk -F, 'NR > 1 && $4 > 0 { s = 1 } NR > 1 && $3 > 0 { d = 1 } END { exit !(s && d) }' \
  "$work/run/signals.csv" || fail "no safe (laser) or no danger (sonar) signal over the link"

# Two status lines after the disconnect, so "stays stopped" can be checked.
log_lines=$(wc -l <"$work/serve_log.csv")
wait_for "[ \$(wc -l <\"$work/serve_log.csv\") -ge $((log_lines + 3)) ]" 10 ||
  fail "the serve log stopped growing"
# serve_log.csv: t_s,x_m,y_m,heading_deg,cmd_v_mps,cmd_omega_radps,v_mps,omega_radps,client,
#                sessions,refused,watchdog_stops,sips_sent,bad_packets
awk -F, -v min_path_m=0.5 '
  NR == 2 { x0 = $2; y0 = $3 }
  NR > 1 {
    if (NR > 2) path += sqrt(($2 - px)^2 + ($3 - py)^2)
    px = $2; py = $3
    if ($9 == 1 && $5 != 0) moving = 1
    n++; x[n] = $2; y[n] = $3; cv[n] = $5; cw[n] = $6; v[n] = $7; c[n] = $9; refused = $11
  }
  function abs(a) { return a < 0 ? -a : a }
  END {
    printf "p3dx_e2e: served robot drove %.2f m; refused %d\n", path, refused
    if (!moving) { print "never commanded to move"; exit 1 }
    if (path < min_path_m) { print "moved less than " min_path_m " m"; exit 1 }
    if (refused < 1) { print "the second client was not counted as refused"; exit 1 }
    for (i = n - 1; i <= n; i++) {
      if (c[i] != 0) { print "client still connected at line " i; exit 1 }
      if (cv[i] != 0 || cw[i] != 0) { print "served command not zero after the client left"; exit 1 }
      if (abs(v[i]) > 0.005) { print "robot still rolling after the client left"; exit 1 }
    }
    if (abs(x[n] - x[n - 1]) > 0.002 || abs(y[n] - y[n - 1]) > 0.002) {
      print "true pose still changing after the client left"; exit 1
    }
  }' "$work/serve_log.csv" || fail "served-world checks (see the line above)"

# --- 5. SIGTERM ------------------------------------------------------------
kill -TERM "$server_pid"
set +e
timeout 10 tail --pid="$server_pid" -f /dev/null
wait "$server_pid"
server_status=$?
set -e
server_pid=""
[ "$server_status" -eq 0 ] || fail "dcabot serve exited with $server_status after SIGTERM"
grep -q "^served: sessions" "$work/serve.out" || fail "no final counters from dcabot serve"
step "$(grep '^served:' "$work/serve.out")"

# --- 6. the real-robot-style recording replayed for every median -----------
[ -s "$work/run/stream.bin" ] || fail "the run recorded no stream.bin"
for median in 15 30 60 120 240; do
  "$dcabot" replay "$work/run" --set "dca.migration.median=$median" --out "$work/replay_M$median" \
    >"$work/replay_M$median.out" 2>&1 || { cat "$work/replay_M$median.out"; fail "replay at M$median failed"; }
  [ -s "$work/replay_M$median/presentations.csv" ] && [ -s "$work/replay_M$median/fpfn.csv" ] &&
    [ -s "$work/replay_M$median/run.done" ] || fail "replay at M$median wrote no complete run folder"
done
cmp -s "$work/replay_M30/presentations.csv" "$work/run/presentations.csv" ||
  fail "replaying the recording with its own median did not reproduce presentations.csv"
! cmp -s "$work/replay_M240/presentations.csv" "$work/run/presentations.csv" ||
  fail "replaying at M240 gave the same presentations as M30"
step "replayed the recording for M15..M240"
step "PASS ($presentations presentations)"
