#!/usr/bin/env bash
# tests/slurm/e2e.sh DCABOT [WORKDIR]: the sweep on a real (throwaway,
# single-node) Slurm equals the same sweep on one machine, byte for byte.
#   1. scripts/slurm-local.sh up (own state folder and ports; torn down by
#      process id on any exit);
#   2. a 3-task array of `sleep 1; hostname` (the cluster itself works);
#   3. `dcabot slurm --tasks 3 --submit` of a shortened sweep (2 medians x
#      2 runs x 20 s), a bounded squeue poll, the merge job's exit code;
#   4. `dcabot sweep` of the same configuration locally; diff -r of the two
#      folders, leaving out slurm/ (scripts and Slurm's .out logs).
# Exit 0 on success, 77 (skip) when not root, 1 on any failure.
set -euo pipefail

[ $# -ge 1 ] || { echo "usage: $0 DCABOT [WORKDIR]" >&2; exit 2; }
root="$(cd "$(dirname "$0")/../.." && pwd)"
dcabot="$(realpath "$1")"
work="${2:-}"
made_work=false
if [ -z "$work" ]; then
  work="$(mktemp -d /tmp/dcabot-slurm-e2e.XXXXXX)"
  made_work=true
fi
mkdir -p "$work"
chmod 755 "$work"  # munged wants every folder above its socket traversable
poll_limit_s="${DCABOT_E2E_TIMEOUT_S:-300}"

log() { echo "e2e: $*"; }
fail() { echo "e2e: FAIL: $*" >&2; exit 1; }

if [ "$(id -u)" -ne 0 ]; then
  log "SKIP: needs root to run slurmd"
  exit 77
fi
[ -x "$dcabot" ] || fail "no executable at $1"

# A cluster of our own, beside any other on this machine.
export DCABOT_SLURM_DIR="$work/cluster"
export DCABOT_SLURM_CTLD_PORT="${DCABOT_SLURM_CTLD_PORT:-6927}"
export DCABOT_SLURM_SLURMD_PORT="${DCABOT_SLURM_SLURMD_PORT:-6928}"
export SLURM_CONF="$DCABOT_SLURM_DIR/slurm.conf"
teardown() {
  local status=$?
  if [ $status -ne 0 ] && [ -d "$DCABOT_SLURM_DIR/log" ]; then
    tail -n 20 "$DCABOT_SLURM_DIR"/log/* >&2 || true
  fi
  "$root/scripts/slurm-local.sh" down || status=1
  if [ $status -eq 0 ] && $made_work; then rm -rf "$work"; fi  # kept for a look when failed
  exit $status
}
trap teardown EXIT
trap 'exit 1' INT TERM

# wait_jobs ID...: bounded poll until squeue lists none of the jobs.
wait_jobs() {
  local ids i
  ids="$(IFS=,; echo "$*")"
  for ((i = 0; i < poll_limit_s * 2; i++)); do
    [ -z "$(squeue -h -j "$ids" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  squeue >&2 || true
  fail "jobs $ids still queued after $poll_limit_s s"
}

# job_ok ID: every job (or array task) with this id completed with exit 0.
job_ok() {
  local info
  info="$(scontrol show job "$1")"
  if echo "$info" | grep -o 'JobState=[A-Z_]*' | grep -qv 'JobState=COMPLETED' ||
    echo "$info" | grep -o ' ExitCode=[0-9:]*' | grep -qv ' ExitCode=0:0'; then
    echo "$info" >&2
    return 1
  fi
}

start_s=$SECONDS
"$root/scripts/slurm-local.sh" up

log "a 3-task array of 'sleep 1; hostname'"
mkdir -p "$work/trivial"
printf '#!/bin/bash\nsleep 1; hostname\n' >"$work/trivial/job.sbatch"
trivial="$(sbatch --parsable --array=0-2 --output="$work/trivial/task-%a.out" \
  "$work/trivial/job.sbatch")"
wait_jobs "$trivial"
job_ok "$trivial" || fail "trivial array $trivial did not complete"
for t in 0 1 2; do
  [ "$(cat "$work/trivial/task-$t.out")" = "$(hostname)" ] || fail "task $t printed no hostname"
done

# The shortened sweep; a space in the folder name checks the scripts' quoting.
short=(--set 'experiment.medians=[30, 60]' --set experiment.runs_per_median=2
  --set experiment.duration_s=20)
on_slurm="$work/on slurm"
local_dir="$work/local"
log "dcabot slurm --tasks 3 --submit"
submit_log="$work/submit.log"
"$dcabot" slurm "$root/experiments.yaml" --out "$on_slurm" --tasks 3 "${short[@]}" \
  --submit >"$submit_log"
ids="$(sed -n 's/^array job \([0-9]*\) .*merge job \([0-9]*\) .*/\1 \2/p' "$submit_log")"
read -r array merge <<<"$ids" || true
[ -n "${merge:-}" ] || { cat "$submit_log" >&2; fail "no job ids in dcabot slurm's output"; }
log "array job $array, merge job $merge"
wait_jobs "$array" "$merge"
job_ok "$array" || fail "an array task of $array failed (logs in $on_slurm/slurm)"
job_ok "$merge" || { cat "$on_slurm"/slurm/merge-*.out >&2; fail "merge job $merge failed"; }
log "slurm part done after $((SECONDS - start_s)) s"

log "the same sweep on this machine"
timeout 300 "$dcabot" sweep "$root/experiments.yaml" --out "$local_dir" "${short[@]}" \
  --progress quiet
if ! diff -r --exclude=slurm "$on_slurm" "$local_dir"; then
  fail "the merged Slurm sweep differs from the local sweep"
fi
files="$(find "$local_dir" -type f | wc -l)"
[ "$files" -gt 4 ] || fail "the local sweep wrote only $files files"
log "PASS: $files files identical; $((SECONDS - start_s)) s in all"
