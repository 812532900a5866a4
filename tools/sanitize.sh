#!/usr/bin/env bash
# Builds Likeness and its tests with Clang, AddressSanitizer and UndefinedBehaviorSanitizer, and with the
# libFuzzer targets of tests/fuzz, into build-sanitize/; then runs every test there: the Catch2 suites, the
# CLI tests and a replay of every fuzz target over its seeds. Without OpenGL (LIKENESS_STUDIO=OFF: no
# renderer, studio or GL package; Mesa's own allocations would be reported as leaks).
# Needs the packages of third_party/debian-packages-sanitize.txt (clang, its sanitizer runtimes); installs
# nothing. Uses the sample case of build/sample when tools/setup.sh has prepared it.
# Usage: tools/sanitize.sh [CMAKE-OPTION...]     Environment: BUILD (default build-sanitize).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build=${BUILD:-build-sanitize}
if ! command -v clang++ >/dev/null 2>&1; then
  echo "sanitize.sh: clang++ not found; install third_party/debian-packages-sanitize.txt first" >&2
  exit 2
fi
sample=()
if [ -f build/sample/skull.ply ]; then
  sample=(-DLIKENESS_CGAL_SKULL="$here/build/sample/data/images/skull_2.9.inr"
          -DLIKENESS_CGAL_HEAD="$here/build/sample/data/meshes/head.off"
          -DLIKENESS_CGAL_SKULL_MESH="$here/build/sample/skull.ply" -DLIKENESS_SAMPLE_DIR="$here/build/sample")
fi
# Line tables are all a sanitizer report needs; full debug information would double the build time.
CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DLIKENESS_SANITIZE=ON -DLIKENESS_FUZZ=ON -DLIKENESS_BENCH=OFF -DLIKENESS_STUDIO=OFF "${sample[@]}" "$@"
cmake --build "$build"
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
