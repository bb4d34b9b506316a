#!/usr/bin/env bash
# Issue 24, classes 1, 2 and 10, end to end against the built dcabot:
#  1. every printable ASCII character and backquoted commands in a scenario's
#     and a cylinder's name (truth) and in a study level (sweep, then plot DIR):
#     gnuplot runs no command and every figure is drawn;
#  2. a user's file in a run folder, a symbolic link for a level folder, a
#     report.md of the user's, `run --out SWEEPDIR`, `--out FILE` and a second
#     sweep into a locked folder: exit 2, nothing of the user's touched;
#  3. `replay --set` of a world key names the key; --dca-seed is never wrapped.
# Usage: labels_and_files.sh PATH/TO/dcabot   (about 20 s)
set -euo pipefail
dcabot=$(realpath "${1:?usage: labels_and_files.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-labels-files.XXXXXX")
lock_pid=""
cleanup() {
  if [ -n "$lock_pid" ] && kill -0 "$lock_pid" 2>/dev/null; then kill "$lock_pid" || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "labels_and_files: FAIL: $*" >&2
  [ -s "$work/err" ] && tail -n 5 "$work/err" >&2
  exit 1
}
step() { echo "labels_and_files: [${SECONDS}s] $*"; }
# expect STATUS TEXT -- ARGS: dcabot ARGS exits STATUS and says TEXT on stderr.
expect() {
  local want=$1 text=$2
  shift 3
  set +e
  "$dcabot" "$@" >"$work/out" 2>"$work/err"
  local status=$?
  set -e
  [ "$status" -eq "$want" ] || fail "dcabot $* exited $status, expected $want"
  grep -qF -- "$text" "$work/err" || fail "dcabot $*: stderr lacks: $text"
}
# A command a label would run: gnuplot runs in the figure's folder.
no_command_ran() {
  [ -z "$(find "$work" -name PWNED)" ] || fail "$1: gnuplot ran a command from a label"
}

# Every printable ASCII character, as a YAML double-quoted string (\" and \\),
# then backquoted commands, also after a backslash.
ascii=""
for code in $(seq 32 126); do ascii+=$(printf "\\$(printf %03o "$code")"); done
yaml_text=${ascii//\\/\\\\}
yaml_text=${yaml_text//\"/\\\"}
name="\"$yaml_text \`touch PWNED\` \\\\\`touch PWNED\`\""
# An object's name is a field of events.csv: every character but the comma
# and the double quote (refused below).
object_text=${yaml_text//,/}
object_text=${object_text//\\\"/}
object_name="\"$object_text \`touch PWNED\` \\\\\`touch PWNED\`\""

# --- 1. labels ------------------------------------------------------------
step "truth: a scenario and a cylinder named with every character"
cat >"$work/scenario.yaml" <<EOF
name: $name
pen: {width_m: 3.0, depth_m: 3.0, wall_height_m: 0.5, wall_thickness_m: 0.05}
start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}
cylinders:
  - {name: $object_name, x_m: 0.9, y_m: 2.1, radius_m: 0.10, height_m: 0.25, anomalous: true}
  - {name: "B \`touch PWNED\`", x_m: 2.1, y_m: 0.9, radius_m: 0.10, height_m: 0.60, anomalous: false}
EOF
"$dcabot" truth --scenario "$work/scenario.yaml" --out "$work/truth" >/dev/null 2>"$work/err" ||
  fail "truth failed"
no_command_ran truth
[ -s "$work/truth/truth.png" ] || fail "truth.png not drawn"
grep -qF '\140touch' "$work/truth/truth.gp" || fail "truth.gp does not hold the backquote as \\140"
{ sed -n 1,3p "$work/scenario.yaml"; echo "cylinders:"
  echo "  - {name: $name, x_m: 0.9, y_m: 2.1}"; } >"$work/comma.yaml"
expect 2 "cylinders[0].name: a name may not hold a comma" -- truth --scenario "$work/comma.yaml" \
  --out "$work/comma"

step "sweep: a study level with every character"
cat >"$work/study.yaml" <<EOF
experiment: {name: labels, medians: [30], runs_per_median: 1, duration_s: 2, seed: 7}
scenario: $root/scenarios/oates2007.yaml
study:
  factors:
    experiment.name: [plain, $name]
EOF
sweep_dir="$work/sweep"
"$dcabot" sweep "$work/study.yaml" --out "$sweep_dir" -j 2 --progress quiet >/dev/null \
  2>"$work/err" || fail "sweep failed"
no_command_ran sweep
ls "$sweep_dir"/figure4*.png >/dev/null 2>&1 || fail "no Figure 4 drawn"
find "$sweep_dir" -maxdepth 1 -name '*.png' -size 0 | grep -q . && fail "an empty PNG"
step "plot DIR: the folder redrawn"
rm -f "$sweep_dir"/*.png
"$dcabot" plot "$sweep_dir" >/dev/null 2>"$work/err" || fail "plot failed"
no_command_ran plot
ls "$sweep_dir"/figure4*.png >/dev/null 2>&1 || fail "plot drew no Figure 4"
[ -z "$(find "$sweep_dir" -maxdepth 1 -name '*.tmp')" ] || fail "a .tmp file left"

# --- 2. writing -----------------------------------------------------------
step "a user's file in a run folder, a level that is a link"
cat >"$work/small.yaml" <<EOF
experiment: {name: small, medians: [30], runs_per_median: 1, duration_s: 2, seed: 7}
scenario: $root/scenarios/oates2007.yaml
EOF
small="$work/small"
mkdir -p "$small/M030/run0"
echo mine >"$small/M030/run0/precious.txt"
expect 2 "precious.txt: not a file dcabot writes" -- sweep "$work/small.yaml" --out "$small" \
  --no-figures --progress quiet
[ "$(cat "$small/M030/run0/precious.txt")" = mine ] || fail "precious.txt changed"
mkdir -p "$work/elsewhere/run0"
echo theirs >"$work/elsewhere/run0/config.yaml"
rm -rf "$small/M030"
ln -s "$work/elsewhere" "$small/M030"
expect 2 "a symbolic link inside the output folder" -- sweep "$work/small.yaml" --out "$small" \
  --force --no-figures --progress quiet
[ "$(cat "$work/elsewhere/run0/config.yaml")" = theirs ] || fail "the link was followed"
rm "$small/M030"
step "a report.md of the user's, then --force"
echo "my notes" >"$small/report.md"
expect 2 "report.md: not written by dcabot" -- sweep "$work/small.yaml" --out "$small" \
  --no-figures --progress quiet
[ ! -e "$small/M030" ] || fail "runs made before the refusal"
"$dcabot" sweep "$work/small.yaml" --out "$small" --no-figures --progress quiet --force \
  >/dev/null 2>"$work/err" || fail "sweep --force failed"
grep -qF "report.md: not written by dcabot: replaced if merge writes it (--force)" "$work/err" ||
  fail "--force did not say what it replaces"
step "run --out SWEEPDIR, --out FILE"
cp "$small/config.yaml" "$work/sweep_config.before"
expect 2 "dcabot deletes only what it wrote" -- run "$work/small.yaml" --out "$small"
cmp -s "$small/config.yaml" "$work/sweep_config.before" || fail "run replaced the sweep's config.yaml"
expect 2 "names a file, not a folder" -- run "$work/small.yaml" --out "$work/small.yaml"
expect 2 "names a file, not a folder" -- sweep "$work/small.yaml" --out "$work/small.yaml"
step "replay --out over a complete run of another configuration"
"$dcabot" replay "$small/M030/run0" --out "$work/replayed" >/dev/null 2>"$work/err" ||
  fail "replay failed"
expect 2 "holds a complete run made with a different configuration" -- replay "$small/M030/run0" \
  --out "$work/replayed" --set dca.migration.median=60
step "a second sweep into a locked folder"
# Another holder of the folder's lock: a process that is `sleep` itself, so killing it frees it.
(exec 9<"$small" && flock -n 9 && exec sleep 30) >/dev/null 2>&1 &
lock_pid=$!
sleep 0.5
expect 2 "another dcabot is writing into this folder" -- sweep "$work/small.yaml" --out "$small" \
  --no-figures --progress quiet
kill "$lock_pid"
lock_pid=""

# --- 3. errors that name their key ----------------------------------------
step "replay with a world key, --dca-seed out of range"
expect 2 "--set sensors.laser.noise_sigma_m=0.02: a stream replay cannot vary this key" -- \
  replay "$small/M030/run0" --out "$work/r2" --set sensors.laser.noise_sigma_m=0.02
for seed in -5 18446744073709551616 1e26 0x10 ''; do
  expect 2 "--dca-seed" -- replay "$small/M030/run0" --out "$work/r3" --dca-seed="$seed"
done
step "all done"
