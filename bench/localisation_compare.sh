#!/bin/sh
# The README's localisation comparison (issue 16): RUNS runs of 600 s at
# median 30 for dead reckoning and MCL, at the default encoder scale error
# (0.001) and at 10x (0.01), two runs at a time, then the table
# (bench/localisation_compare.cpp). Runs with the same index share their world
# (seeds do not depend on the method), so the comparison is paired.
#   bench/localisation_compare.sh [DCABOT [OUT [RUNS]]]
set -eu
dcabot=${1:-build/cli/dcabot}
out=${2:-/tmp/dcabot_localisation_compare}
runs=${3:-10}
compare=$(dirname "$dcabot")/../bench/dcabot_localisation_compare
i=0
while [ "$i" -lt "$runs" ]; do
  for drift in 0.001 0.01; do
    for method in dead_reckoning mcl; do echo "$method $drift $i"; done
  done
  i=$((i + 1))
done | xargs -P 2 -L 1 sh -c '
  dir='"$out"'/$0_$1/M030/run$2
  [ -f "$dir/run.done" ] && exit 0
  '"$dcabot"' run experiments.yaml --median 30 --run $2 --set robot.localisation.method=$0 \
    --set sensors.encoders.scale_error_sigma=$1 --out "$dir" >/dev/null'
for drift in 0.001 0.01; do
  echo "## sensors.encoders.scale_error_sigma = $drift, $runs runs"
  "$compare" "$out/dead_reckoning_$drift/M030" "$out/mcl_$drift/M030" "$runs"
done
