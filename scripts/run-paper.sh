#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install, build, and run the
# paper's sweep (M15..M240 x 3 runs x 600 s) from experiments.yaml, leaving
# CSVs and figures in results/oates2007/. Extra arguments go to `dcabot sweep`.
# It installs only what building and running need (no compilers for the
# sanitizers, no test or benchmark libraries: scripts/test.sh adds those).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build" -DDCABOT_BUILD_TESTS=OFF -DDCABOT_BUILD_BENCH=OFF
cd "$root"
exec "$root/build/cli/dcabot" sweep experiments.yaml "$@"
