#!/usr/bin/env bash
# End to end: settings that were accepted and then ignored now take effect
# (issue 24, class 4). Usage: tests/e2e/settings_e2e.sh PATH/TO/dcabot
#  1. sense --config with sensors.noise: false reads as --noise off (it stayed noisy);
#  2. run without --median runs the file's (or --set's) dca.migration.median
#     (--set dca.migration.median=60 ran M30), and its config.yaml says so;
#  3. run of a file with a study leaves the study out of its config.yaml.
# About 5 s (three 1 s runs).
set -euo pipefail

dcabot=$(realpath "${1:?usage: settings_e2e.sh PATH/TO/dcabot}")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dcabot-settings-e2e.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "settings_e2e: FAIL: $*" >&2; exit 1; }

printf 'sensors:\n  noise: false\n' >"$work/quiet.yaml"
pose=(--scenario "$root/scenarios/oates2007.yaml" --pose 1.5,0.4,90)
"$dcabot" sense "${pose[@]}" --config "$work/quiet.yaml" --out "$work/file" >/dev/null
"$dcabot" sense "${pose[@]}" --noise off --out "$work/off" >/dev/null
"$dcabot" sense "${pose[@]}" --out "$work/on" >/dev/null
cmp -s "$work/file/laser.csv" "$work/off/laser.csv" || fail "sensors.noise: false is not --noise off"
cmp -s "$work/file/laser.csv" "$work/on/laser.csv" && fail "--noise on gave the noiseless scan"
"$dcabot" sense "${pose[@]}" --config "$work/quiet.yaml" --noise on --out "$work/forced" >/dev/null
cmp -s "$work/forced/laser.csv" "$work/on/laser.csv" || fail "--noise on does not win over the file"

"$dcabot" run "$root/experiments.yaml" --set dca.migration.median=60 --duration 1 \
  --out "$work/m60" >/dev/null
grep -q '^    median: 60$' "$work/m60/config.yaml" || fail "--set dca.migration.median=60 did not run M60"
"$dcabot" run "$root/experiments.yaml" --median 60 --duration 1 --out "$work/m60b" >/dev/null
cmp -s "$work/m60/presentations.csv" "$work/m60b/presentations.csv" ||
  fail "--set dca.migration.median=60 is not --median 60"

printf 'experiment:\n  duration_s: 1\nstudy:\n  factors:\n    dca.cells: [5, 6]\n' >"$work/study.yaml"
"$dcabot" run "$work/study.yaml" --out "$work/study" >/dev/null
grep -q '^study:' "$work/study/config.yaml" && fail "run wrote the file's study into config.yaml"
echo "settings_e2e: ok"
