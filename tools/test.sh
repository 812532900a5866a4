#!/usr/bin/env bash
# Builds (configuring build/ first if needed) and runs the whole test suite with CTest. Where the development
# data (../shared/data) is not beside this checkout, or the assimp-testmodels package is not installed, the
# test cases that need it are not run: CTest's summary counts only the tests that ran, and the script ends by
# naming the cases it left out.
# Extra arguments go to ctest (for example -L fitting, or -LE slow).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
[ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build
stand_ins=$(ctest --test-dir build -N -L left-out)
if ! grep -q "Total Tests: [1-9]" <<<"$stand_ins"; then
  ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
  exit 0
fi
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE left-out "$@"
echo "== not run: these test cases need data that is not here (../shared/data beside this checkout, or a Debian corpus)"
listing=$(ctest --test-dir build -L left-out -V 2>/dev/null | sed -n 's/^[0-9]*: \(left out\|  - \)/\1/p')
echo "$listing"
echo "not run: $(grep -c '^  - ' <<<"$listing" || true) test cases and $(grep -c '^left out' <<<"$listing" || true) CTest entries (not counted as passed)"
