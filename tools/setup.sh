#!/usr/bin/env bash
# Installs the Debian 12 packages Likeness needs, fetches the sample case, configures and builds
# Likeness into build/, and prepares the sample skull and default template in build/sample.
# Run from anywhere; uses sudo for apt-get when not root.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
packages=$(grep -v '^\s*#' third_party/debian-packages.txt | tr '\n' ' ')
as_root=""
[ "$(id -u)" -eq 0 ] || as_root="sudo"
export DEBIAN_FRONTEND=noninteractive
$as_root apt-get update -q
# shellcheck disable=SC2086
$as_root apt-get install -y -q --no-install-recommends $packages
# The sample case's sources (Debian libcgal-demo), also used by the tests of the sample skull and head.
tools/fetch_sample.sh build/sample
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLIKENESS_CGAL_SKULL="$here/build/sample/data/images/skull_2.9.inr" \
  -DLIKENESS_CGAL_HEAD="$here/build/sample/data/meshes/head.off" \
  -DLIKENESS_CGAL_SKULL_MESH="$here/build/sample/skull.ply" -DLIKENESS_SAMPLE_DIR="$here/build/sample" "$@"
cmake --build build
tools/prepare_sample.sh
