#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install, build with warnings as
# errors, run every test (unit, end-to-end, Slurm), then the unit tests again
# built with AddressSanitizer and UndefinedBehaviorSanitizer, and the fuzzers
# for a bounded time. CI (.ci/run) calls exactly this.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
started=$(date +%s)
stage() { echo; echo "=== $* ($(( $(date +%s) - started )) s)"; }

stage "installing packages"
"$root/scripts/install-deps.sh" --tests

stage "building (Release, -Werror, unity batches as the main job builds)"
# The libraries in unity batches (cmake/Unity.cmake), as scripts/run-paper.sh
# builds them, so the suite tests what users run. The sanitizer build below
# batches its libraries too: file by file it took 573 s of a 1465 s run with
# fleets (issue 25), too near the 25-minute budget; the tests are compiled
# file by file in both, and a developer's scripts/build.sh is file by file.
"$root/scripts/build.sh" "$root/build-ci" -DDCABOT_WERROR=ON -DDCABOT_BUILD_BENCH=ON -DDCABOT_UNITY=ON

stage "running the test suite"
ctest --test-dir "$root/build-ci" --output-on-failure -j 2 --timeout 600

stage "building the unit tests with ASan + UBSan"
# Only the unit-test executables: -O1 keeps compile and run times short.
cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DDCABOT_SANITIZE=ON -DDCABOT_WERROR=ON -DDCABOT_UNITY=ON \
  -DDCABOT_BUILD_BENCH=OFF >"$root/build-asan.configure.log"
# Not sim's and render's own tests: those modules wrap Bullet and OSMesa, and
# their code still runs under the sanitizers in every run the experiment tests
# make; leaving them out saves about 80 s of the 25-minute CI budget.
mapfile -t unit_targets < <(cmake --build "$root/build-asan" --target help |
  sed -n 's/^\(dcabot_[a-z0-9_]*_tests\):.*/\1/p' | grep -v -x -e dcabot_sim_tests -e dcabot_render_tests)
cmake --build "$root/build-asan" -j "${DCABOT_JOBS:-$(nproc)}" --target "${unit_targets[@]}"

stage "running the unit tests under ASan + UBSan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-asan" -L unit --output-on-failure -j 2 --timeout 900

if [ -x "$root/fuzz/run.sh" ]; then
  stage "fuzzing the ARCOS decoders and the file readers (bounded)"
  "$root/fuzz/run.sh" 15
fi

if [ -x "$root/tests/slurm/e2e.sh" ]; then
  stage "Slurm job array end to end"
  "$root/tests/slurm/e2e.sh" "$root/build-ci/cli/dcabot"
fi

stage "all tests passed"
