#!/usr/bin/env bash
# Runs one hostile case against the built dcabot: run_case.sh DCABOT CASE.
# A case is one file in cases/ whose comment lines say what to run and what
# must come out:
#   # run: ARGS          dcabot's arguments (shell words); {case} is this file,
#                        {root} the source tree, {out} a fresh folder, {input} a file
#                        that `make` wrote
#   # make: SHELL LINE   optional: writes {input} first (a case too big to check in)
#   # exit: N            the exit status
#   # message: TEXT      (repeatable) must appear in stderr; placeholders as above
# Also checked: the command ends within 5 s and 500 MB of memory, and {out}
# holds nothing (no output folder that looks complete).
set -euo pipefail
dcabot=$1
case=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out="$work/out"
input="$work/input.yaml"
fail() { echo "FAIL $(basename "$case"): $*"; echo "--- stderr:"; cat "$work/stderr" 2>/dev/null; exit 1; }
subst() {
  local s=$1
  s=${s//\{case\}/$case}
  s=${s//\{root\}/$root}
  s=${s//\{out\}/$out}
  s=${s//\{input\}/$input}
  printf '%s' "$s"
}
header() { sed -n "s/^# $1: //p" "$case"; }
args=$(header run)
want=$(header exit)
[ -n "$args" ] && [ -n "$want" ] || fail "no '# run:' or '# exit:' line"
make=$(header make)
if [ -n "$make" ]; then (cd "$work" && eval "$(subst "$make")"); fi

start=$(date +%s%N)
set +e
(
  ulimit -v 2097152  # a hard stop at 2 GiB of address space; the check below is 500 MB resident
  eval "exec /usr/bin/time -f %M -o \"\$work/rss\" timeout 10 \"\$dcabot\" $(subst "$args")"
) >"$work/stdout" 2>"$work/stderr"
status=$?
set -e
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
rss_kb=$(tail -n 1 "$work/rss" 2>/dev/null || echo 0)

[ "$status" -ne 124 ] || fail "still running after 10 s"
[ "$status" -eq "$want" ] || fail "exit status $status, expected $want"
while IFS= read -r fragment; do
  fragment=$(subst "$fragment")
  grep -qF -- "$fragment" "$work/stderr" || fail "stderr lacks: $fragment"
done < <(header message)
[ "$elapsed_ms" -lt 5000 ] || fail "took $elapsed_ms ms (at most 5000)"
[ "$rss_kb" -lt 512000 ] || fail "peak memory $rss_kb KB (at most 500 MB)"
if [ -e "$out" ] && [ -n "$(ls -A "$out")" ]; then fail "wrote into {out}: $(ls "$out")"; fi
echo "ok $(basename "$case"): exit $status in $elapsed_ms ms, $((rss_kb / 1024)) MB: $(head -c 300 "$work/stderr")"
