#!/usr/bin/env bash
# Installs the Debian/Ubuntu packages pregrasp-bench needs, then configures and
# builds it in build/ (Release). Safe to run again.
#   scripts/setup.sh            install + build
#   PGB_SKIP_APT=1 scripts/setup.sh   build only
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake git pkg-config
  libeigen3-dev liburdfdom-dev libfcl-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libassimp-dev liboctomap-dev
  libgtest-dev libgmock-dev libbenchmark-dev libompl-dev ompl-demos
  clang clang-format
  python3 python3-numpy python3-scipy python3-matplotlib python3-yaml
)

if [[ "${PGB_SKIP_APT:-0}" != "1" ]]; then
  SUDO=""
  if [[ "$(id -u)" != "0" ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}" >/dev/null
fi

JOBS="${PGB_JOBS:-$(nproc 2>/dev/null || echo 2)}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${PGB_CMAKE_ARGS:-}
cmake --build build -j"$JOBS"
