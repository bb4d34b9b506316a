#!/usr/bin/env bash
# Installs the Debian 12 packages dcabot needs. Idempotent; safe to run on a
# machine that already has them.
#   scripts/install-deps.sh          what building and running dcabot needs
#                                    (scripts/run-paper.sh: the paper's sweep and figures)
#   scripts/install-deps.sh --tests  that and what the tests, benchmarks, sanitizer
#                                    build and fuzzers need (scripts/test.sh, CI), with ROS 1's
#                                    bag library for `dcabot export --rosbag` and its tests
set -euo pipefail
build_and_run=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libyaml-cpp-dev libcli11-dev libfmt-dev
  libbullet-dev libeigen3-dev libboost-math-dev libopencv-dev libosmesa6-dev mesa-common-dev
  libfuzzylite-dev libpng-dev
  gnuplot-nox
)
tests=(
  libgtest-dev libgmock-dev libbenchmark-dev
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libtf2-msgs-dev
  libvisualization-msgs-dev libstd-msgs-dev python3-rosbag
  clang libclang-rt-14-dev
  time
)
packages=("${build_and_run[@]}")
case "${1:-}" in
  "") ;;
  --tests) packages+=("${tests[@]}") ;;
  *) echo "usage: $0 [--tests]" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get -o DPkg::Lock::Timeout=600 update -qq
$sudo apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
