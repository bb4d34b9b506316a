#!/usr/bin/env bash
# The command line's conventions (issue #23), on the built binary:
#  1. every line of `dcabot --help` fits 80 columns, one summary per subcommand;
#  2. the defaults agree three ways, each read from the schema by another path:
#     the reference table (`dcabot config --reference`), a command's --help
#     (printed by CLI11), and the saved configuration (`dcabot config FILE`);
#  3. the old spellings still work, with a warning: `--config FILE`, sweep's
#     `--threads`, slurm's `--cpus-per-task`; and a value outside the schema's
#     range is refused with exit 2.
# Usage: tests/e2e/cli_e2e.sh PATH/TO/dcabot
set -euo pipefail

dcabot=$(realpath "${1:?usage: cli_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-cli-e2e.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "cli_e2e: FAIL: $*" >&2; exit 1; }
cd "$root"

# 1. --help fits 80 columns, and each subcommand has its one line.
"$dcabot" --help >"$work/help.txt"
awk 'length($0) > 80 { print "line " NR " has " length($0) " columns: " $0; bad = 1 }
     END { exit bad }' "$work/help.txt" || fail "dcabot --help is wider than 80 columns"
for sub in config run replay sweep merge plot calibrate truth sense train compare dca serve slurm video; do
  grep -Eq "^  $sub +[a-z]" "$work/help.txt" || fail "no one-line summary of $sub in dcabot --help"
  "$dcabot" "$sub" --help >/dev/null || fail "dcabot $sub --help failed"
done

# 2. Defaults: reference table = --help = saved configuration.
"$dcabot" config --reference >"$work/reference.md"
reference_default() {  # the default column of key $1, without its backquotes
  awk -F' [|] ' -v key="\`$1\`" '$1 == "| " key { gsub(/`/, "", $3); print $3; exit }' \
    "$work/reference.md"
}
printf 'experiment:\n  name: defaults\n' >"$work/defaults.yaml"
"$dcabot" config "$work/defaults.yaml" >"$work/saved.yaml"
saved() { grep -E "^ *$1: " "$work/saved.yaml" | head -n 1 | sed -E "s/^ *$1: //"; }

median_ref=$(reference_default dca.migration.median)
median_saved=$(saved median)
median_help=$("$dcabot" run --help | sed -nE 's/^ *--median [^= ]*=([0-9]+).*/\1/p')
[ -n "$median_ref" ] && [ "$median_ref" = "$median_saved" ] && [ "$median_ref" = "$median_help" ] ||
  fail "dca.migration.median: reference '$median_ref', config.yaml '$median_saved', run --help '$median_help'"

seed_ref=$(reference_default experiment.seed)
seed_saved=$(saved seed)
seed_help=$("$dcabot" dca --help | tr '\n' ' ' | sed -nE 's/.*default seed ([0-9]+).*/\1/p')
[ -n "$seed_ref" ] && [ "$seed_ref" = "$seed_saved" ] && [ "$seed_ref" = "$seed_help" ] ||
  fail "experiment.seed: reference '$seed_ref', config.yaml '$seed_saved', dca --help '$seed_help'"

for key in pamp_min safe_max; do  # the threshold classifier's, read by robot from config only
  ref=$(reference_default classifier.threshold.$key)
  [ -n "$ref" ] && [ "$ref" = "$(saved $key)" ] || fail "classifier.threshold.$key disagrees"
done

# A range from the schema, refused with exit 2 before anything runs.
set +e
"$dcabot" train experiments.yaml --out "$work/m.yml" --hidden 0 >"$work/out" 2>"$work/err"
status=$?
set -e
[ $status -eq 2 ] || fail "train --hidden 0 exited $status, not 2"
grep -q "1..1000" "$work/err" || fail "train --hidden 0 does not name the range: $(cat "$work/err")"

# 3. Old spellings: --config FILE (warned), the same output as FILE.
"$dcabot" config --config "$work/defaults.yaml" >"$work/old.yaml" 2>"$work/old.err"
cmp -s "$work/old.yaml" "$work/saved.yaml" || fail "config --config FILE differs from config FILE"
grep -q "deprecated" "$work/old.err" || fail "config --config gave no deprecation warning"
set +e
"$dcabot" config "$work/defaults.yaml" --config "$work/defaults.yaml" >/dev/null 2>&1
status=$?
set -e
[ $status -eq 2 ] || fail "FILE and --config FILE together exited $status, not 2"

# sweep --threads: a one-second sweep in threads, warned, with the bytes of --workers threads.
tiny=(--duration 1 --set 'experiment.medians=[30]' --set experiment.runs_per_median=1
      --no-figures --progress quiet)
"$dcabot" sweep experiments.yaml "${tiny[@]}" --out "$work/old" --threads 2>"$work/sweep.err" ||
  fail "sweep --threads failed: $(tail -n 3 "$work/sweep.err")"
grep -q "deprecated" "$work/sweep.err" || fail "sweep --threads gave no deprecation warning"
"$dcabot" sweep experiments.yaml "${tiny[@]}" --out "$work/new" --workers threads 2>/dev/null ||
  fail "sweep --workers threads failed"
cmp -s "$work/old/M030/run0/fpfn.csv" "$work/new/M030/run0/fpfn.csv" ||
  fail "sweep --threads and --workers threads differ"

# slurm: -j and --cpus-per-task are one option.
"$dcabot" slurm experiments.yaml --out "$work/s1" -j 3 --sbatch true >/dev/null
"$dcabot" slurm experiments.yaml --out "$work/s2" --cpus-per-task 3 --sbatch true >/dev/null
for d in s1 s2; do
  grep -rq "cpus-per-task=3" "$work/$d" || fail "slurm ($d) did not set --cpus-per-task=3"
done

echo "cli_e2e: ok"
