#!/usr/bin/env bash
# Builds (configuring build/ first if needed) and runs the whole test suite with CTest.
# Extra arguments go to ctest (for example -L fitting, or -LE slow).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
[ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build
ctest --test-dir build --output-on-failure "$@"
