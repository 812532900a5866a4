#!/bin/sh
# Rebuilds the shipped template heads from the development data:
#   assets/templates/ict-head.json        from ict-face-model/head-neutral.obj + ict-head-landmarks.json
#   assets/templates/makehuman-head.json  from makehuman-head/head.obj + makehuman-head-landmarks.json
# Usage: tools/build_templates.sh [DATA]   (DATA: the shared data folder, default ../shared/data)
# Environment: LIKENESS (default build/bin/likeness); TEMPLATE_OPTIONS, extra options for every
# `likeness template build` (e.g. "--face-levels 2"); ICT_OPTIONS, extra options for the ICT head only.
# The landmark files are made by tools/place_head_landmarks.py; rerun it first to move a landmark:
#   python3 tools/place_head_landmarks.py ict DATA/ict-face-model/head-neutral.obj assets/templates/ict-head-landmarks.json
#   python3 tools/place_head_landmarks.py makehuman DATA/makehuman-head/head.obj assets/templates/makehuman-head-landmarks.json
set -eu
cd "$(dirname "$0")/.."
DATA=${1:-../shared/data}
LIKENESS=${LIKENESS:-build/bin/likeness}
OUT=assets/templates
for f in "$DATA/ict-face-model/head-neutral.obj" "$DATA/makehuman-head/head.obj"; do
  [ -f "$f" ] || { echo "build_templates.sh: $f not found (give the data folder as the argument)" >&2; exit 1; }
done
# shellcheck disable=SC2086
"$LIKENESS" template build --mesh "$DATA/ict-face-model/head-neutral.obj" \
  --landmarks "$OUT/ict-head-landmarks.json" --out "$OUT/ict-head.json" ${TEMPLATE_OPTIONS:-} ${ICT_OPTIONS:-}
# shellcheck disable=SC2086
"$LIKENESS" template build --mesh "$DATA/makehuman-head/head.obj" \
  --landmarks "$OUT/makehuman-head-landmarks.json" --out "$OUT/makehuman-head.json" ${TEMPLATE_OPTIONS:-}
