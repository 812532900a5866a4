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
# Environment: BUILD (default build-fuzz; build-sanitize, as tools/sanitize.sh configures it, also works),
# JOBS (build jobs, default 2), PARALLEL (targets fuzzed at once, default the number of cores), FUZZ_SEED
# (libFuzzer's -seed; default 0, a fresh one each run: with a fixed seed and a fresh corpus a run repeats
# the same inputs, as far as its time allows).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
seconds=${1:-30}
[ $# -gt 0 ] && shift
case $seconds in '' | *[!0-9]*) echo "fuzz.sh: SECONDS must be a number, not '$seconds'" >&2; exit 2 ;; esac
build=${BUILD:-build-fuzz}
jobs=${JOBS:-2}
parallel=${PARALLEL:-$(nproc)}
seed=${FUZZ_SEED:-0}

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
seeds="$work/seeds"
tests/fuzz/gather_seeds.sh "$build/bin/write_fuzz_seeds" "$seeds" "${targets[@]}"

# One target: its row of the table in $work/logs/<target>.row, and a line in <target>.found on a finding.
fuzz_one() {
  local t=$1 corpus="$work/corpus/$1" findings="$work/findings/$1" log="$work/logs/$1.log"
  mkdir -p "$corpus" "$findings" "$work/tmp"
  rm -f "$work/logs/$t.found"
  local before after new status=0 execs rate
  before=$(find "$findings" -type f | wc -l)
  TMPDIR="$work/tmp" nice "$build/bin/$t" -max_total_time="$seconds" -seed="$seed" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$corpus" "$seeds/$t" >"$log" 2>&1 || status=$?
  after=$(find "$findings" -type f | wc -l)
  new=$((after - before))
  [ "$status" -ne 0 ] && [ "$new" -eq 0 ] && new=1  # died without an artifact (e.g. at startup)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  printf '%-24s %12s %10s %9s\n' "$t" "${execs:-0}" "${rate:-?}" "$new" >"$work/logs/$t.row"
  if [ "$new" -gt 0 ]; then
    echo "fuzz.sh: $t: finding(s) in $findings (log: $log)" >&2
    echo "$new" >"$work/logs/$t.found"
  fi
}

mkdir -p "$work/logs"
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
wait

found=0
printf '%-24s %12s %10s %9s\n' target execs execs/s findings
for t in "${targets[@]}"; do
  cat "$work/logs/$t.row"
  [ -f "$work/logs/$t.found" ] && found=1
done
echo "($seconds s per target, $parallel at a time; corpora in $work/corpus)"
rm -rf "$work/tmp"
exit "$found"
