#!/bin/sh
# Rebuilds the shipped template heads from the development data:
#   assets/templates/ict-head.json        from ict-face-model/head-neutral.obj + ict-head-landmarks.json
#   build/makehuman-head.json             from makehuman-head/head.obj + makehuman-head-landmarks.json
#                                         (for inspection: its mouth does not fit yet, so it does not ship)
# Usage: tools/build_templates.sh [DATA]   (DATA: the shared data folder, default ../shared/data)
# Environment: LIKENESS (default build/bin/likeness); TEMPLATE_OPTIONS, extra options for every
# `likeness template build` (e.g. "--face-levels 2"); ICT_OPTIONS, extra options for the ICT head only;
# ICT_MODES, how many identity modes ship with it (default 5).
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
# The ICT head runs down to the shoulders: cut at the neck (60 mm below the chin in front, rising to the
# nape). Its first 5 identity modes ride with it (the count chosen by likeness_bench_prior on
# mean-skull-skin; docs/accuracy.md).
"$LIKENESS" template build --mesh "$DATA/ict-face-model/head-neutral.obj" \
  --landmarks "$OUT/ict-head-landmarks.json" --out "$OUT/ict-head.json" --crop-below -120 --crop-tilt 25 \
  --modes "$DATA/ict-face-model/identity-modes.f32" --mode-count "${ICT_MODES:-5}" ${TEMPLATE_OPTIONS:-} ${ICT_OPTIONS:-}
# shellcheck disable=SC2086
# MakeHuman: built for inspection, not shipped (assets/templates/README.md).
"$LIKENESS" template build --mesh "$DATA/makehuman-head/head.obj" \
  --landmarks "$OUT/makehuman-head-landmarks.json" --out build/makehuman-head.json --crop-below -120 --crop-tilt 25 ${TEMPLATE_OPTIONS:-}
