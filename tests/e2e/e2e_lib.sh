# Shared by the p3dx e2e scripts (sourced, not run). The caller sets $work
# (a temporary folder) and $dcabot, $root; the EXIT trap kills what was started.
server_pids=""
run_pid=""

cleanup() {
  for pid in $run_pid $server_pids; do
    if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid" 2>/dev/null || true; fi
  done
  [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "${e2e_name}: FAIL: $*" >&2
  for f in "$work"/*.out "$work"/*.err "$work"/*.csv; do
    if [ -s "$f" ]; then
      echo "--- $(basename "$f") (last lines)" >&2
      tail -n 15 "$f" >&2
    fi
  done
  exit 1
}
step() { echo "${e2e_name}: [${SECONDS}s] $*"; }

# Waits up to $2 seconds for the shell condition $1.
wait_for() {
  local deadline=$((SECONDS + $2))
  until eval "$1"; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.2
  done
}

# start_serve NAME [serve options...]: `dcabot serve` on a free ARCOS port,
# output in $work/NAME.out/.err; sets $arcos_port and $serve_pid.
start_serve() {
  local name=$1
  shift
  "$dcabot" serve --scenario "$root/scenarios/oates2007.yaml" --port 0 "$@" \
    >"$work/$name.out" 2>"$work/$name.err" &
  serve_pid=$!
  server_pids="$server_pids $serve_pid"
  wait_for "grep -q '^arcos:' '$work/$name.out'" 30 || fail "dcabot serve ($name) did not come up"
  arcos_port=$(sed -n 's|^arcos: tcp://127.0.0.1:\([0-9]*\)$|\1|p' "$work/$name.out")
  [ -n "$arcos_port" ] || fail "no ARCOS port in $name.out"
}

# stop_serve PID NAME: SIGTERM, exit status 0, and the final counters printed.
stop_serve() {
  kill -TERM "$1"
  set +e
  timeout 10 tail --pid="$1" -f /dev/null
  wait "$1"
  local status=$?
  set -e
  [ "$status" -eq 0 ] || fail "dcabot serve ($2) exited with $status after SIGTERM"
  grep -q "^served: sessions" "$work/$2.out" || fail "no final counters from dcabot serve ($2)"
}

# p3dx_yaml FILE DURATION_S PORT [CAMERA]: an experiment file for device: p3dx.
p3dx_yaml() {
  cat >"$1" <<EOF
experiment:
  name: p3dx_e2e
  duration_s: $2
  seed: 2007
  output: $work/results
scenario: $root/scenarios/oates2007.yaml
device: p3dx
p3dx:
  port: "tcp://127.0.0.1:$3"
  laser_port: ""
  camera: "${4:-}"
EOF
}

# session_processed OUT SESSION NAME: how many NAME commands the server
# processed in that session (its "session N: ... processed A 1 B 2" line).
session_processed() {
  awk -v s="session $2:" -v name="$3" '
    index($0, s) == 1 {
      n = split($0, f, " ")
      for (i = 1; i < n; i++) if (f[i] == name) { print f[i + 1]; found = 1 }
    }
    END { if (!found) print 0 }' "$1"
}
