#!/usr/bin/env bash
# End to end: a fleet of two device: p3dx robots, one of which is lost.
# Usage: tests/e2e/fleet_lost_e2e.sh PATH/TO/dcabot
# Robot "scout" is served by a `dcabot serve`, robot "guard" by a `dcabot serve
# --no-laser`: guard's laser stays silent, so after p3dx.sensor_timeout_s its
# link fails. Then:
#  - guard is stopped (its server processed ENABLE 0 in its session) and
#    recorded as lost: error.txt in robot1/, no run.done there;
#  - scout goes on to the end: robot0/ holds a complete run (run.done);
#  - the fleet run is not marked complete: no run.done at the top, an
#    error.txt naming the lost robot, exit status 1.
# About 10 s of wall time.
set -euo pipefail

dcabot=$(realpath "${1:?usage: fleet_lost_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-e2e-lost.XXXXXX")
e2e_name=fleet_lost_e2e
# shellcheck source=e2e_lib.sh
. "$(dirname "$0")/e2e_lib.sh"

start_serve scout --camera-port -1
scout_pid=$serve_pid
scout_port=$arcos_port
start_serve guard --camera-port -1 --no-laser
guard_pid=$serve_pid
guard_port=$arcos_port
step "scout on $scout_port, guard (no laser) on $guard_port"

p3dx_yaml "$work/fleet.yaml" 6 "$scout_port"
cat >>"$work/fleet.yaml" <<EOF
robots:
  - {name: scout, start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}}
  - {name: guard, start: {x_m: 1.5, y_m: 2.6, heading_deg: 270},
     p3dx: {port: "tcp://127.0.0.1:$guard_port"}}
EOF
set +e
"$dcabot" run "$work/fleet.yaml" --median 30 --run 0 --out "$work/run" >"$work/run.out" \
  2>"$work/run.err"
status=$?
set -e
[ "$status" -eq 1 ] || fail "the fleet run with a lost robot exited with $status, not 1"
grep -q "robots lost: guard: laser: no scan for 2.0 s" "$work/run.err" ||
  fail "the run's error does not name the lost robot"
[ ! -e "$work/run/run.done" ] || fail "a fleet run with a lost robot was marked complete"
grep -q "robots lost: guard" "$work/run/error.txt" || fail "no top-level error.txt naming guard"
grep -q "laser: no scan" "$work/run/robot1/error.txt" || fail "no error.txt in the lost robot's folder"
[ ! -e "$work/run/robot1/run.done" ] || fail "the lost robot's folder was marked complete"
[ -f "$work/run/robot0/run.done" ] || fail "the robot that went on has no run.done"
cycles=$(sed -n 's/^cycles: //p' "$work/run/robot0/run.done")
[ "$cycles" -ge 50 ] || fail "scout recorded only $cycles cycles"
step "guard lost, scout went on for $cycles cycles"

wait_for "grep -q '^session 1:' '$work/guard.out'" 5 || fail "guard's session did not end"
[ "$(session_processed "$work/guard.out" 1 ENABLE0)" -eq 1 ] ||
  fail "the lost robot was not stopped (no ENABLE 0 in its session)"
wait_for "grep -q '^session 1:' '$work/scout.out'" 5 || fail "scout's session did not end"
[ "$(session_processed "$work/scout.out" 1 ENABLE0)" -eq 1 ] || fail "scout was not stopped at the end"
step "both robots stopped (ENABLE 0 in each session)"
stop_serve "$scout_pid" scout
stop_serve "$guard_pid" guard
step "PASS"
