#!/usr/bin/env bash
# gather_seeds.sh WRITER OUT TARGET...: one seed folder per fuzz target, OUT/<target>/, gathered from
#   - the repository's own files of that format (tests/data, assets),
#   - tests/fuzz/corpus/<name>/ (committed seeds and the inputs of fixed findings),
#   - the seeds WRITER (build/bin/write_fuzz_seeds) writes for the formats the repository has no file of.
# Used by tools/fuzz.sh before fuzzing and by the fuzz replay tests (tests/fuzz/CMakeLists.txt).
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: gather_seeds.sh WRITER OUT TARGET..." >&2; exit 2; }
writer=$1
out=$2
shift 2
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
rm -rf "$out"
mkdir -p "$out"
generated="$out/.generated"
"$writer" "$generated" assets

# The repository's files that seed a target (by its name without _fuzz).
repository_seeds() {
  case $1 in
    obj | stl | ply | off | gltf) echo tests/data/mesh/broken ;;
    dowels) echo tests/data/forensic/one-on-cgal-skull.json tests/data/forensic/off-skull.json \
                 assets/cases/cgal-skull/dowels.json ;;
    skin_landmarks) echo assets/templates/cgal-head-landmarks.json assets/templates/ict-head-landmarks.json \
                         assets/templates/makehuman-head-landmarks.json ;;
    landmark_picks) echo tests/data/forensic/manual-landmarks ;;
    reference_network) echo assets/networks ;;
    tissue_depth_csv) echo assets/tissue-depth ;;
    growth_landmarks) echo assets/cases/cgal-skull/growth-landmarks.json ;;
    growth_atlas) echo assets/growth/riolo.json ;;
    dicom) echo tests/data/volume/broken ;;
  esac
}

for target in "$@"; do
  name=${target%_fuzz}
  folder="$out/$target"
  mkdir -p "$folder"
  for s in $(repository_seeds "$name") "tests/fuzz/corpus/$name" "$generated/$name"; do
    if [ -d "$s" ]; then
      find "$s" -type f -exec cp {} "$folder/" \;
    elif [ -f "$s" ]; then
      cp "$s" "$folder/"
    fi
  done
  if [ -z "$(ls -A "$folder")" ]; then
    echo "gather_seeds.sh: no seeds for $target" >&2
    exit 1
  fi
done
rm -rf "$generated"
