#!/usr/bin/env bash
# Fetches the default sample case's sources from Debian's libcgal-demo package into a cache folder
# (default build/sample): the CT-derived skull volume data/images/skull_2.9.inr and the generic head
# data/meshes/head.off, both inside /usr/share/doc/libcgal-dev/data.tar.gz of that package. Uses
# `apt-get download` + `dpkg -x`, so it works where a machine excludes /usr/share/doc. Idempotent.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cache="${1:-$here/build/sample}"
mkdir -p "$cache"
cd "$cache"
if [ -f data/images/skull_2.9.inr ] && [ -f data/meshes/head.off ]; then
  exit 0
fi
rm -rf package ./*.deb
apt-get download libcgal-demo
dpkg -x libcgal-demo_*.deb package
tar -xzf package/usr/share/doc/libcgal-dev/data.tar.gz data/images/skull_2.9.inr data/meshes/head.off
rm -rf package ./*.deb
echo "sample sources in $cache/data"
