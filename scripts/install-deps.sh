#!/usr/bin/env bash
# Installs every Debian 12 package dcabot needs to build, test and plot.
# Idempotent; safe to run on a machine that already has them.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbullet-dev libeigen3-dev libboost-math-dev libopencv-dev libosmesa6-dev mesa-common-dev
  libfuzzylite-dev libpng-dev
  gnuplot-nox clang libclang-rt-14-dev
  time
)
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
