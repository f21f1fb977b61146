#!/usr/bin/env bash
# Runs the whole test suite: the formatting check, then with CTest the C++ tests, the
# command-line tests and the script tests (tests/scripts/, one CTest test per module), JOBS at
# a time. Expects scripts/setup.sh to have built build/.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${PGB_JOBS:-$(nproc 2>/dev/null || echo 2)}"
scripts/check-format.sh
(cd build && ctest --output-on-failure -j"$JOBS")
