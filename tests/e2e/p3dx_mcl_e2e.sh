#!/usr/bin/env bash
# End to end: Monte Carlo localisation on the real-robot code path (device:
# p3dx) against the simulator served over the P3-DX protocol. Usage:
#   tests/e2e/p3dx_mcl_e2e.sh PATH/TO/dcabot
#  1. `dcabot serve --model p3dx`;
#  2. a p3dx run with robot.localisation.method mcl (the SIP pose as odometry,
#     the laser over the link), keeping its raw sensors;
#  3. trajectory.csv holds the estimate beside the SIP pose, config.yaml names
#     the method (run.done has no errors: no truth on this path), and the
#     estimate stays near the SIP pose it is fed;
#  4. the recording is localised again offline with other filter parameters.
set -euo pipefail

dcabot=$(realpath "${1:?usage: p3dx_mcl_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
duration_s=${P3DX_E2E_DURATION_S:-12}
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-e2e-mcl.XXXXXX")
e2e_name=p3dx_mcl_e2e
# shellcheck source=e2e_lib.sh
. "$(dirname "$0")/e2e_lib.sh"

# --- 1. the server -----------------------------------------------------------
start_serve serve --model p3dx
server_pid=$serve_pid
step "serve pid $server_pid, ARCOS on $arcos_port"

# --- 2. the run, device: p3dx, MCL -----------------------------------------
p3dx_yaml "$work/e2e.yaml" "$duration_s" "$arcos_port"
"$dcabot" run "$work/e2e.yaml" --median 30 --run 0 --out "$work/run" --record-sensors \
  --set robot.localisation.method=mcl >"$work/run.out" 2>"$work/run.err" ||
  fail "the p3dx run with mcl failed"
step "run: $(cat "$work/run.out")"
stop_serve "$server_pid" serve
server_pids=""

# --- 3. the estimate beside the SIP pose, near the served truth ------------
head -n 1 "$work/run/trajectory.csv" | grep -q ",est_x_m,est_y_m,est_heading_deg$" ||
  fail "trajectory.csv has no estimate columns: $(head -n 1 "$work/run/trajectory.csv")"
grep -q "^    method: mcl$" "$work/run/config.yaml" || fail "the run's config.yaml does not say mcl"
# trajectory.csv: t_s,true_x_m,true_y_m,true_heading_deg,dr_x_m,dr_y_m,dr_heading_deg,est_x_m,...
# Without ground truth the true and dr columns hold the SIP pose. The filter is
# fed that pose as odometry and the laser: over 12 s it must stay within 0.1 m
# of it and inside the pen, and differ from it somewhere (it ran).
awk -F, '
  NR > 1 {
    gap = sqrt(($8 - $5)^2 + ($9 - $6)^2)
    if (gap > worst) worst = gap
    if (gap > 0) moved_apart = 1
    if ($8 < 0 || $8 > 3 || $9 < 0 || $9 > 3) outside = 1
  }
  END {
    printf "p3dx_mcl_e2e: the estimate stays within %.3f m of the SIP pose\n", worst
    if (!moved_apart) { print "the estimate never differs from the SIP pose: no filter ran"; exit 1 }
    if (worst > 0.1 || outside) { print "the estimate left the SIP pose or the pen"; exit 1 }
  }' "$work/run/trajectory.csv" || fail "estimate checks (see the line above)"

# --- 4. localised again offline from sensors.bin ---------------------------
[ -s "$work/run/sensors.bin" ] || fail "the run kept no sensors.bin"
"$dcabot" replay "$work/run" --from sensors --set robot.localisation.particles=100 \
  --out "$work/relocalised" >"$work/replay.out" 2>&1 || { cat "$work/replay.out"; fail "replay failed"; }
[ -s "$work/relocalised/trajectory.csv" ] || fail "the offline localisation wrote no trajectory"
head -n 1 "$work/relocalised/trajectory.csv" | grep -q ",est_x_m," || fail "no estimate offline"
! cmp -s "$work/relocalised/trajectory.csv" "$work/run/trajectory.csv" ||
  fail "100 particles gave the very estimate of the run's own filter"
step "PASS: localised on the p3dx path and again offline with 100 particles"
