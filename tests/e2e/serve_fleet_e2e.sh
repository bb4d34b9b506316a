#!/usr/bin/env bash
# End to end: `dcabot serve --robots 2`. Usage: tests/e2e/serve_fleet_e2e.sh PATH/TO/dcabot
#  1. overlapping ARCOS and camera port runs are refused, exit status 2;
#  2. two robots on free ports: a ready line each, ARCOS ports P and P + 1,
#     robot 1 one spacing (0.6 m) left of the scenario's start;
#  3. each robot's camera stream delivers a JPEG frame;
#  4. `dcabot run` with device: p3dx for 5 s of wall time drives robot 1 only:
#     in the log (a robot column) robot 1 moved and robot 0 stood still;
#  5. SIGTERM: exit status 0 and a counter line per robot, the session on robot 1's;
#  6. a fleet of two device: p3dx robots (a robots: list, robot 1 with its own
#     p3dx.port) against a second `serve --robots 2`: both served robots
#     move, each had one session, and the run folder holds robot0/ and robot1/.
# About 20 s of wall time.
set -euo pipefail

dcabot=$(realpath "${1:?usage: serve_fleet_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-e2e.XXXXXX")
e2e_name=serve_fleet_e2e
# shellcheck source=e2e_lib.sh
. "$(dirname "$0")/e2e_lib.sh"

# --- 1. overlapping port runs ----------------------------------------------
set +e
"$dcabot" serve --scenario "$root/scenarios/oates2007.yaml" --robots 3 --port 8101 \
  --camera-port 8103 >"$work/overlap.out" 2>"$work/overlap.err"
status=$?
set -e
[ "$status" -eq 2 ] || fail "overlapping port runs: exit status $status, not 2"
grep -q "8103..8105 overlap the ARCOS ports 8101..8103" "$work/overlap.err" ||
  fail "overlapping port runs: no message naming them"
step "overlapping ports refused: $(cat "$work/overlap.err")"

# --- 2. two robots ---------------------------------------------------------
start_serve serve --robots 2 --camera-port 0 --log "$work/serve_log.csv"
server_pid=$serve_pid
ready_line() { sed -n "s|^robot $1: arcos tcp://127.0.0.1:\([0-9]*\), camera http://127.0.0.1:\([0-9]*\)/, start (\(.*\))$|\\$2|p" "$work/serve.out"; }
port0=$(ready_line 0 1)
port1=$(ready_line 1 1)
[ -n "$port0" ] || fail "no ready line for robot 0"
[ -n "$port1" ] || fail "no ready line for robot 1"
[ "$port0" = "$arcos_port" ] || fail "robot 0's port $port0 is not the arcos: line's $arcos_port"
[ "$port1" -eq $((port0 + 1)) ] || fail "robot 1 on $port1, not $port0 + 1"
[ "$(ready_line 1 3)" = "0.9, 0.4, 90 deg" ] || fail "robot 1 starts at $(ready_line 1 3)"
step "robots on ARCOS ports $port0 and $port1"

# --- 3. each camera --------------------------------------------------------
for robot in 0 1; do
  camera_port=$(ready_line $robot 2)
  exec 3<>"/dev/tcp/127.0.0.1/$camera_port"
  printf 'GET / HTTP/1.0\r\n\r\n' >&3
  timeout 1 cat <&3 >"$work/camera$robot.bin" || true
  exec 3<&-
  LC_ALL=C grep -qaP '^\xff\xd8\xff' "$work/camera$robot.bin" ||
    fail "no JPEG from robot $robot's camera (port $camera_port)"
done
step "both cameras stream"

# --- 4. a p3dx run drives robot 1 ------------------------------------------
p3dx_yaml "$work/e2e.yaml" 5 "$port1"
"$dcabot" run "$work/e2e.yaml" --median 30 --run 0 --out "$work/run" \
  >"$work/run.out" 2>"$work/run.err" || fail "dcabot run against robot 1 failed"
sleep 1.2  # one more log line once the run has gone
# The robot's first and last logged position: moved (m) from its first line.
moved() {  # moved ROBOT [LOG]
  awk -F, -v r="$1" 'NR > 1 && $1 == r { if (!seen) { x0 = $3; y0 = $4; seen = 1 } x = $3; y = $4 }
    END { printf "%.3f\n", sqrt((x - x0) ^ 2 + (y - y0) ^ 2) }' "${2:-$work/serve_log.csv}"
}
moved0=$(moved 0)
moved1=$(moved 1)
awk -v m="$moved1" 'BEGIN { exit !(m > 0.2) }' || fail "robot 1 moved only $moved1 m"
awk -v m="$moved0" 'BEGIN { exit !(m < 0.001) }' || fail "robot 0 moved $moved0 m"
step "robot 1 moved $moved1 m, robot 0 $moved0 m"

# --- 5. SIGTERM ------------------------------------------------------------
kill -TERM "$server_pid"
set +e
timeout 10 tail --pid="$server_pid" -f /dev/null
wait "$server_pid"
status=$?
set -e
[ "$status" -eq 0 ] || fail "dcabot serve exited with $status after SIGTERM"
grep -q "^served robot 0: sessions 0 " "$work/serve.out" || fail "robot 0 had a session"
grep -q "^served robot 1: sessions 1 " "$work/serve.out" || fail "robot 1 had no session"
server_pids=""

# --- 6. a p3dx fleet of two ------------------------------------------------
start_serve fleet --robots 2 --camera-port -1 --log "$work/fleet_log.csv"
fleet_pid=$serve_pid
p3dx_yaml "$work/fleet.yaml" 5 "$arcos_port"
cat >>"$work/fleet.yaml" <<EOF
robots:
  - {name: scout, start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}}
  - {name: guard, start: {x_m: 0.9, y_m: 0.4, heading_deg: 90},
     p3dx: {port: "tcp://127.0.0.1:$((arcos_port + 1))"}}
EOF
"$dcabot" run "$work/fleet.yaml" --median 30 --run 0 --out "$work/fleet_run" \
  >"$work/fleet_run.out" 2>"$work/fleet_run.err" || fail "the p3dx fleet run failed"
sleep 1.2  # one more log line once the run has gone
for robot in 0 1; do
  m=$(moved $robot "$work/fleet_log.csv")
  awk -v m="$m" 'BEGIN { exit !(m > 0.2) }' || fail "fleet: served robot $robot moved only $m m"
  [ -s "$work/fleet_run/robot$robot/trajectory.csv" ] || fail "fleet: no robot$robot/trajectory.csv"
done
[ -f "$work/fleet_run/run.done" ] || fail "fleet: the run is not marked complete"
kill -TERM "$fleet_pid"
set +e
timeout 10 tail --pid="$fleet_pid" -f /dev/null
wait "$fleet_pid"
status=$?
set -e
[ "$status" -eq 0 ] || fail "the fleet's dcabot serve exited with $status after SIGTERM"
for robot in 0 1; do
  grep -q "^served robot $robot: sessions 1 " "$work/fleet.out" ||
    fail "fleet: served robot $robot had not one session"
done
step "p3dx fleet: the served robots moved $(moved 0 "$work/fleet_log.csv") and $(moved 1 "$work/fleet_log.csv") m"
step "ok"
