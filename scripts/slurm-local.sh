#!/usr/bin/env bash
# slurm-local.sh up|down|status|env: a throwaway single-node Slurm on this
# machine (Debian's slurm-wlm + munge), for trying `dcabot slurm` on a laptop
# and for the CI test. Everything lives in one state folder
# ($DCABOT_SLURM_DIR, default /tmp/dcabot-slurm): config, munge key, spools,
# logs and the daemons' process ids. Needs root (slurmd launches the jobs).
# Client commands need SLURM_CONF; `eval "$(scripts/slurm-local.sh env)"`.
#
# Made for machines without systemd and without usable cgroups v2: the daemons
# run in the foreground (-D/-F) as background processes of this script, process
# tracking is proctrack/linuxproc, no task plugin, no accounting database.
set -euo pipefail

state="${DCABOT_SLURM_DIR:-/tmp/dcabot-slurm}"
ctld_port="${DCABOT_SLURM_CTLD_PORT:-6917}"   # not Slurm's 6817/6818, to
slurmd_port="${DCABOT_SLURM_SLURMD_PORT:-6918}"  # never meet a real install
wait_s="${DCABOT_SLURM_WAIT_S:-60}"
conf="$state/slurm.conf"
socket="$state/munge/munge.socket.2"
export SLURM_CONF="$conf"
daemons=(munged slurmctld slurmd)  # start order; stopped in reverse

say() { echo "slurm-local: $*"; }
die() { echo "slurm-local: error: $*" >&2; exit 1; }

# alive NAME: the saved pid still runs the program NAME (not a reused pid).
alive() {
  local pidfile="$state/$1.pid" pid
  [ -f "$pidfile" ] || return 1
  pid="$(cat "$pidfile")"
  [ -n "$pid" ] && [ "$(ps -p "$pid" -o comm= 2>/dev/null)" = "$1" ]
}

install_packages() {
  local missing=()
  for p in slurm-wlm munge; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}" ||
    { apt-get -o DPkg::Lock::Timeout=600 update -qq &&
      apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"; }
}

write_conf() {
  local host cpus mem_mb
  host="$(hostname -s)"
  cpus="$(nproc)"
  mem_mb="$(free -m | awk '/^Mem:/ {print $2}')"
  cat >"$conf" <<EOF
# Written by scripts/slurm-local.sh; removed by 'slurm-local.sh down'.
ClusterName=dcabot
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=100000
ReturnToService=2
StateSaveLocation=$state/spool/ctld
SlurmdSpoolDir=$state/spool/d
SlurmctldPidFile=$state/spool/slurmctld.pidfile
SlurmdPidFile=$state/spool/slurmd.pidfile
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  say "wrote $conf (node $host, $cpus CPUs, $mem_mb MB)"
}

# start NAME ARGS...: runs a daemon in its own session (so it outlives the
# caller's process group) and saves its pid.
start() {
  local name="$1"
  shift
  setsid "$@" </dev/null >>"$state/log/$name.stdout" 2>&1 &
  echo $! >"$state/$name.pid"
  say "started $name (pid $!)"
}

# wait_for SECONDS DESCRIPTION COMMAND...: polls COMMAND every 0.2 s.
wait_for() {
  local limit="$1" what="$2" i
  shift 2
  for ((i = 0; i < limit * 5; i++)); do
    "$@" && return 0
    sleep 0.2
  done
  die "timed out after ${limit} s waiting for $what (logs in $state/log)"
}

# ready NAME COMMAND...: COMMAND succeeds; stops waiting at once if NAME died.
ready() {
  local name="$1"
  shift
  if ! alive "$name"; then
    tail -n 5 "$state/log/$name"* >&2 || true
    die "$name exited during start-up (logs in $state/log)"
  fi
  "$@"
}

ctld_up() { scontrol ping 2>/dev/null | grep -q 'is UP'; }
node_idle() { sinfo -h -o '%T' 2>/dev/null | grep -qx 'idle'; }

# munged refuses a socket whose folder's ancestors others cannot traverse.
check_traversable() {
  local dir="$state"
  while [ "$dir" != / ]; do
    dir="$(dirname "$dir")"
    [ "$(( 0$(stat -c %a "$dir") & 1 ))" -eq 1 ] ||
      die "$dir is not traversable by others (mode $(stat -c %a "$dir")); munged needs that: chmod o+x it or set DCABOT_SLURM_DIR"
  done
}

up() {
  if alive munged && alive slurmctld && alive slurmd; then
    say "already up ($conf)"
    return 0
  fi
  [ "$(id -u)" -eq 0 ] || die "must run as root (slurmd launches jobs as their users)"
  for d in "${daemons[@]}"; do
    alive "$d" && die "$d still runs from a half-started cluster: run 'down' first"
  done
  install_packages
  mkdir -p "$state"
  check_traversable
  mkdir -p "$state/munge" "$state/spool/ctld" "$state/spool/d" "$state/log"
  chmod 755 "$state" "$state/munge"  # munged refuses a socket folder others can write
  if [ ! -f "$state/munge.key" ]; then
    dd if=/dev/urandom of="$state/munge.key" bs=1024 count=1 status=none
    say "created munge key $state/munge.key"
  fi
  chmod 600 "$state/munge.key"
  write_conf
  start munged munged -F --key-file="$state/munge.key" --socket="$socket" \
    --pid-file="$state/munge/munged.pidfile" --log-file="$state/log/munged.log" \
    --seed-file="$state/munge/munged.seed"
  wait_for 10 "the munge socket" ready munged test -S "$socket"
  start slurmctld slurmctld -D -i -f "$conf"
  wait_for "$wait_s" "slurmctld" ready slurmctld ctld_up
  start slurmd slurmd -D -f "$conf"
  wait_for "$wait_s" "the node to be idle" ready slurmd node_idle
  say "up: node $(hostname -s) idle; export SLURM_CONF=$conf"
}

cancel_jobs() {
  alive slurmctld || return 0
  local jobs
  jobs="$(squeue -h -o '%A' 2>/dev/null || true)"
  [ -z "$jobs" ] && return 0
  say "cancelling jobs: ${jobs//$'\n'/ }"
  # shellcheck disable=SC2086
  scancel $jobs || true
  local i
  for ((i = 0; i < 50; i++)); do
    [ -z "$(squeue -h -o '%A' 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  say "jobs still listed after 10 s; stopping anyway"
}

stop() {
  local name="$1" pid i
  if ! alive "$name"; then
    [ -f "$state/$name.pid" ] && say "$name not running"
    return 0
  fi
  pid="$(cat "$state/$name.pid")"
  say "stopping $name (pid $pid)"
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < 50; i++)); do
    alive "$name" || return 0
    sleep 0.2
  done
  say "$name ignored SIGTERM for 10 s; sending SIGKILL"
  kill -KILL "$pid" 2>/dev/null || true
  for ((i = 0; i < 25; i++)); do
    alive "$name" || return 0
    sleep 0.2
  done
  die "$name (pid $pid) would not stop"
}

down() {
  if [ ! -d "$state" ]; then
    say "already down (no $state)"
    return 0
  fi
  cancel_jobs
  stop slurmd
  stop slurmctld
  stop munged
  rm -rf "$state"
  say "down: removed $state"
}

status() {
  local d
  for d in "${daemons[@]}"; do
    if alive "$d"; then
      echo "$d: running (pid $(cat "$state/$d.pid"))"
    else
      echo "$d: not running"
    fi
  done
  if alive slurmctld; then
    sinfo
    squeue
  fi
}

case "${1:-}" in
  up) up ;;
  down) down ;;
  status) status ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *)
    echo "usage: $0 up|down|status|env   (state in \$DCABOT_SLURM_DIR, default /tmp/dcabot-slurm)" >&2
    exit 2
    ;;
esac
