#!/usr/bin/env bash
# Builds (configuring build/ first if needed) and runs the whole test suite with CTest, then names the test
# cases left out because the development data (../shared/data) is not beside this checkout.
# Extra arguments go to ctest (for example -L fitting, or -LE slow).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
[ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build
ctest --test-dir build --output-on-failure "$@"
if ctest --test-dir build -N -L left-out | grep -q "Total Tests: [1-9]"; then
  echo "== left out (shown as skipped above): they need the development data, ../shared/data"
  ctest --test-dir build -L left-out -V 2>/dev/null | sed -n 's/^[0-9]*: \(left out\|  - \)/\1/p'
fi
