#!/usr/bin/env bash
# Prepares the default sample case in build/sample with Likeness's own commands: the skull mesh
# segmented from CGAL's skull volume (isovalue 2.9) and the default template head fitted to CGAL's
# generic head with the skin landmarks of assets/templates/cgal-head-landmarks.json.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
sample=build/sample
tools/fetch_sample.sh "$sample"
bin=build/bin/likeness
[ -f "$sample/skull.ply" ] || "$bin" segment --ct "$sample/data/images/skull_2.9.inr" --bone 2.9 --skull "$sample/skull.ply"
# Rebuilt when the landmark file changes (the template stores the landmarks' (u,v)).
[ "$sample/template.json" -nt assets/templates/cgal-head-landmarks.json ] || "$bin" template build --mesh "$sample/data/meshes/head.off" \
  --landmarks assets/templates/cgal-head-landmarks.json --out "$sample/template.json"
