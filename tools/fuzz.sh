#!/usr/bin/env bash
# Fuzzes every reader with libFuzzer: configures build-fuzz with clang++ (-DLIKENESS_FUZZ=ON
# -DLIKENESS_SANITIZE=ON), builds every *_fuzz target and the seed writer, runs each target for SECONDS
# (default 30) on its seeds and prints a table: target, execs, execs/s, findings.
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]     (TARGET: e.g. nrrd_fuzz; default all)
# Installs nothing: needs clang++ (Debian 12: apt-get install clang). Exits 1 on any finding, 2 when it
# cannot run. Each run grows build-fuzz/fuzz/corpus/<target>/ (kept between runs); findings are written
# to build-fuzz/fuzz/findings/<target>/ (crash-, leak-, oom-, timeout-<sha1>); replay one with
#   build-fuzz/bin/<target> <file>
# The file-reading targets write their input to $TMPDIR/likeness-fuzz-<pid>/ (here build-fuzz/fuzz/tmp).
# Every run is limited to -rss_limit_mb=2048 (an allocation past it is a finding) and -timeout=20.
# Environment: BUILD (default build-fuzz), JOBS (build jobs, default 2).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
seconds=${1:-30}
[ $# -gt 0 ] && shift
case $seconds in '' | *[!0-9]*) echo "fuzz.sh: SECONDS must be a number, not '$seconds'" >&2; exit 2 ;; esac
build=${BUILD:-build-fuzz}
jobs=${JOBS:-2}

if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz.sh: clang++ not found; install it first (Debian 12: apt-get install clang)" >&2
  exit 2
fi

all=(obj_fuzz stl_fuzz ply_fuzz off_fuzz gltf_fuzz
     nrrd_fuzz nhdr_fuzz mha_fuzz mhd_fuzz inr_fuzz inrgz_fuzz dicom_fuzz gzip_fuzz
     dowels_fuzz skin_landmarks_fuzz landmark_picks_fuzz reference_network_fuzz tissue_depth_csv_fuzz
     growth_landmarks_fuzz growth_weights_fuzz growth_atlas_fuzz template_fuzz project_fuzz)
if [ $# -gt 0 ]; then targets=("$@"); else targets=("${all[@]}"); fi

mkdir -p "$build"
if ! CXX=clang++ CC=clang cmake -S . -B "$build" -G Ninja -DLIKENESS_FUZZ=ON -DLIKENESS_SANITIZE=ON \
  -DLIKENESS_BENCH=OFF -DLIKENESS_STUDIO=OFF >"$build/fuzz-configure.log" 2>&1; then
  cat "$build/fuzz-configure.log" >&2
  exit 2
fi
nice cmake --build "$build" -j "$jobs" --target "${targets[@]}" write_fuzz_seeds

work="$build/fuzz"
generated="$work/seeds"
rm -rf "$generated"
"$build/bin/write_fuzz_seeds" "$generated" assets

# The seed folders of a target: the repository's own files, the committed corpus and the generated seeds.
seeds() {
  local name=${1%_fuzz}
  case $name in
    obj | stl | ply | off) echo tests/data/mesh/broken ;;
    gltf) echo tests/data/mesh/broken ;;
    dowels) echo tests/data/forensic/one-on-cgal-skull.json tests/data/forensic/off-skull.json \
                 assets/cases/cgal-skull/dowels.json ;;
    skin_landmarks) echo assets/templates/cgal-head-landmarks.json assets/templates/ict-head-landmarks.json \
                         assets/templates/makehuman-head-landmarks.json ;;
    landmark_picks) echo tests/data/forensic/manual-landmarks ;;
    reference_network) echo assets/networks ;;
    tissue_depth_csv) echo assets/tissue-depth ;;
    growth_landmarks) echo assets/cases/cgal-skull/growth-landmarks.json ;;
    growth_atlas) echo assets/growth/riolo.json ;;
  esac
  [ -d "tests/fuzz/corpus/$name" ] && echo "tests/fuzz/corpus/$name"
  [ -d "$generated/$name" ] && echo "$generated/$name"
  return 0
}

found=0
rows=()
for t in "${targets[@]}"; do
  corpus="$work/corpus/$t"
  findings="$work/findings/$t"
  log="$work/logs/$t.log"
  mkdir -p "$corpus" "$findings" "$work/logs" "$work/tmp"
  # libFuzzer takes folders; single seed files are copied into a folder of their own.
  single="$work/single/$t"
  rm -rf "$single"
  mkdir -p "$single"
  dirs=()
  for s in $(seeds "$t"); do
    if [ -d "$s" ]; then dirs+=("$s"); else cp "$s" "$single/"; fi
  done
  dirs+=("$single")
  before=$(find "$findings" -type f | wc -l)
  status=0
  TMPDIR="$work/tmp" nice "$build/bin/$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$corpus" "${dirs[@]}" >"$log" 2>&1 || status=$?
  after=$(find "$findings" -type f | wc -l)
  new=$((after - before))
  [ "$status" -ne 0 ] && [ "$new" -eq 0 ] && new=1  # died without an artifact (e.g. at startup)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  execs=${execs:-0}
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  rows+=("$(printf '%-24s %12s %10s %9s' "$t" "$execs" "${rate:-?}" "$new")")
  if [ "$new" -gt 0 ]; then
    found=1
    echo "fuzz.sh: $t: finding(s) in $findings (log: $log)" >&2
  fi
done

printf '%-24s %12s %10s %9s\n' target execs execs/s findings
printf '%s\n' "${rows[@]}"
echo "($seconds s per target; corpora in $work/corpus)"
rm -rf "$work/tmp"
exit "$found"
