#!/usr/bin/env bash
# End to end: the real-robot code path (device: p3dx) against the simulator
# served over the P3-DX protocol. Usage: tests/e2e/p3dx_e2e.sh PATH/TO/dcabot
#  1. `dcabot serve --model p3dx` on free ports (it binds port 0 and prints the
#     ports it got), with a once-a-second log of the true pose and the served
#     command; a p3dx reports positions in units of 0.485 mm;
#  2. the MJPEG camera stream delivers a JPEG frame;
#  3. `dcabot run` with device: p3dx for 20 s of wall time; meanwhile a second
#     ARCOS client is refused;
#  4. the run's files exist, antigen were presented, the laser and sonar came
#     over the link, the robot moved in the served world, and it stopped (and
#     stays stopped) once the client had gone; the client's odometric path and
#     the served true path agree (the units round-trip);
#  5. SIGTERM stops the server cleanly (exit status 0), and its count shows the
#     run's ENABLE 0 and CLOSE processed;
#  6. the recording replays for every median;
#  7. and for every other classifier kind (ddca, threshold, fuzzy, and an MLP
#     trained on two short simulated runs).
set -euo pipefail

dcabot=$(realpath "${1:?usage: p3dx_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
duration_s=${P3DX_E2E_DURATION_S:-20}
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-e2e.XXXXXX")
e2e_name=p3dx_e2e
# shellcheck source=e2e_lib.sh
. "$(dirname "$0")/e2e_lib.sh"

# --- 1. the server, emulating a p3dx: 0.485 mm per SIP position unit --------
start_serve serve --camera-port 0 --model p3dx --log "$work/serve_log.csv"
server_pid=$serve_pid
camera_port=$(sed -n 's|^camera: http://127.0.0.1:\([0-9]*\)/$|\1|p' "$work/serve.out")
[ -n "$camera_port" ] || fail "no camera port in the serve output"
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
p3dx_yaml "$work/e2e.yaml" "$duration_s" "$arcos_port" "http://127.0.0.1:$camera_port/"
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
grep -q "^p3dx: connected to .*; model p3dx (from its SYNC2 subclass; 0.485 mm per position unit" \
  "$work/run.err" || fail "the run's log does not name the model p3dx"

# --- 4. what the run wrote and what the served world saw -------------------
for f in config.yaml signals.csv trajectory.csv presentations.csv mcav.csv fpfn.csv run.done; do
  [ -s "$work/run/$f" ] || fail "run file $f missing or empty"
done
grep -qx "robot_model: p3dx" "$work/run/run.done" && grep -qx "robot_model_from: SYNC2" "$work/run/run.done" ||
  fail "run.done does not record the model in use (p3dx, from SYNC2)"
grep -q "^coverage_area: none" "$work/run/run.done" ||
  fail "run.done claims an area covered without a true pose"
grep -q "^coverage_types: {presented: [1-9]" "$work/run/run.done" ||
  fail "run.done does not count the antigen types the p3dx run presented"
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

# The units round-trip: the client's odometric path (trajectory.csv, from the
# SIPs, 10 Hz) against the served true path (serve_log.csv, 1 Hz) and final
# pose. Read as millimetres, 0.485 mm units would make the first 2.06x the second.
awk -F, '
  FNR == 1 { file++; next }
  file == 1 { if (FNR > 2) odo += sqrt(($5 - ox)^2 + ($6 - oy)^2); ox = $5; oy = $6 }
  file == 2 { if (FNR > 2) tru += sqrt(($2 - tx)^2 + ($3 - ty)^2); tx = $2; ty = $3 }
  END {
    ratio = odo / tru
    gap = sqrt((ox - tx)^2 + (oy - ty)^2)
    printf "p3dx_e2e: odometric path %.2f m, true path %.2f m (ratio %.3f); final poses %.3f m apart\n", odo, tru, ratio, gap
    if (tru < 0.5) { print "the served robot hardly moved"; exit 1 }
    if (ratio < 0.9 || ratio > 1.1) { print "odometric and true paths disagree"; exit 1 }
    if (gap > 0.15) { print "odometric and true final poses disagree"; exit 1 }
  }' "$work/run/trajectory.csv" "$work/serve_log.csv" || fail "units did not round-trip (see above)"

# --- 5. SIGTERM ------------------------------------------------------------
stop_serve "$server_pid" serve
server_pids=""
grep -q "^session 1: .*processed .*CLOSE 1 .*ENABLE0 1 " "$work/serve.out" ||
  fail "the server did not process the run's ENABLE 0 and CLOSE"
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

# --- 7. the recording replayed with every other classifier kind -------------
"$dcabot" train "$root/experiments.yaml" --runs 2 --duration 10 -j 2 --runs-dir "$work/training" \
  --out "$work/mlp.yml" >"$work/train.out" 2>&1 || { cat "$work/train.out"; fail "train failed"; }
for kind in ddca threshold fuzzy mlp; do
  "$dcabot" replay "$work/run" --set "classifier.kind=$kind" --set "classifier.mlp.model=$work/mlp.yml" \
    --out "$work/replay_$kind" >"$work/replay_$kind.out" 2>&1 ||
    { cat "$work/replay_$kind.out"; fail "replay with kind $kind failed"; }
  [ -s "$work/replay_$kind/run.done" ] && [ -s "$work/replay_$kind/fpfn.csv" ] ||
    fail "replay with kind $kind wrote no complete run folder"
  ! cmp -s "$work/replay_$kind/presentations.csv" "$work/run/presentations.csv" ||
    fail "kind $kind presented exactly what the DCA did"
done
# A deciding kind presents each cycle's copies at once, as cell -1.
awk -F, 'NR > 1 && $2 != -1 { bad = 1 } END { exit bad }' "$work/replay_threshold/presentations.csv" ||
  fail "the threshold kind's presentations are not all cell -1"
step "replayed the recording with ddca, threshold, fuzzy and mlp"
step "PASS ($presentations presentations)"
