#!/usr/bin/env bash
# Runs the whole test suite: the C++ tests (CTest), the script tests, and the
# formatting check. Expects scripts/setup.sh to have built build/.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${PGB_JOBS:-$(nproc 2>/dev/null || echo 2)}"
scripts/check-format.sh
(cd build && ctest --output-on-failure -j"$JOBS")
if [[ -d tests/scripts ]]; then
  /usr/bin/python3 -m unittest discover -s tests/scripts -p 'test_*.py' -v
fi
