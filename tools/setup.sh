#!/usr/bin/env bash
# Installs the Debian 12 packages Likeness needs, then configures and builds it into build/.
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
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
cmake --build build
