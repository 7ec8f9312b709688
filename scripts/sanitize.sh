#!/usr/bin/env bash
# The sanitizer and fuzzing check: configures a clang build with ROADCALIB_SANITIZE (ASan + UBSan)
# and ROADCALIB_FUZZ (libFuzzer), builds a subset of the unit tests and the fuzz targets of
# tests/fuzz, runs the unit tests, then runs each fuzz target over its seed corpus
# (tests/fuzz/corpus/NAME, the regression inputs) and fuzzes it for FUZZ_SECONDS more.
# Exits non-zero on a failed unit test or sanitizer report, and on any fuzzer finding, naming the
# target and the input it kept (BUILD/fuzz/NAME/crashes/). scripts/test.sh runs it after ctest.
# Usage: scripts/sanitize.sh
#   environment: SANITIZE_BUILD_DIR (default build-sanitize), FUZZ_SECONDS (default 20 per
#   target), JOBS (default nproc), UNIT_TESTS (default "calib_io_tests calib_cost_tests"),
#   SANITIZE_SKIP (gtest patterns left out)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${SANITIZE_BUILD_DIR:-$root/build-sanitize}
fuzz_seconds=${FUZZ_SECONDS:-60}
# A fixed seed and count of inputs: the same inputs on every machine, so a run that passed here
# passes in CI (FUZZ_RUNS=-1 with FUZZ_SECONDS for open-ended fuzzing).
fuzz_runs=${FUZZ_RUNS:-2000}
fuzz_seed=${FUZZ_SEED:-1}
jobs=${JOBS:-$(nproc)}
read -r -a unit_tests <<<"${UNIT_TESTS:-calib_io_tests calib_cost_tests}"

# NAME:MAX_LEN for each fuzz target: the largest input it makes, above its largest seed.
fuzzers=(
  kitti_calib:8192 kitti_timestamp:512 kitti_oxts:2048 velodyne_bin:4096 pcd:4096
  extrinsic_file:2048 native_drive:8192 options_yaml:8192 calibration_json:16384
)

stage_start=$SECONDS
timings=()
stage_done() {
  timings+=("$1: $((SECONDS - stage_start)) s")
  stage_start=$SECONDS
}

"$root/scripts/install_dependencies.sh"
if [ ! -d "$root/../shared/data/kitti_raw" ]; then
  echo "sanitize: $root/../shared/data/kitti_raw is missing (tests and fuzz_kitti_oxts read it)" >&2
  exit 2
fi

# -O1 with line tables for readable stack traces; assertions stay on (no NDEBUG).
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
  -DROADCALIB_SANITIZE=ON -DROADCALIB_FUZZ=ON -DROADCALIB_BUILD_BENCHMARKS=OFF
stage_done configure

targets=("${unit_tests[@]}")
for entry in "${fuzzers[@]}"; do targets+=("fuzz_${entry%%:*}"); done
nice cmake --build "$build_dir" -j "$jobs" --target "${targets[@]}"
stage_done build

export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
symbolizer=$(command -v llvm-symbolizer || true)
[ -z "$symbolizer" ] || export ASAN_SYMBOLIZER_PATH=$symbolizer

skip=${SANITIZE_SKIP-}

failures=()
for test in "${unit_tests[@]}"; do
  echo "== sanitize: $test"
  # The tests run from the build folder, as ctest runs them.
  if ! (cd "$build_dir" && "$build_dir/tests/$test" --gtest_brief=1 "--gtest_filter=-$skip"); then
    failures+=("unit test $test failed or a sanitizer reported (output above)")
  fi
done
stage_done "unit tests (${unit_tests[*]})"

for entry in "${fuzzers[@]}"; do
  name=${entry%%:*}
  max_len=${entry##*:}
  work="$build_dir/fuzz/$name"
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/crashes"
  echo "== sanitize: fuzz_$name, $fuzz_runs inputs (seed $fuzz_seed) within $fuzz_seconds s"
  # New inputs go to the first folder, so the checked-in corpus is only read; the target's
  # scratch folder goes under TMPDIR, which a crash leaves behind.
  if TMPDIR="$work" "$build_dir/tests/fuzz/fuzz_$name" -max_total_time="$fuzz_seconds" \
      -runs="$fuzz_runs" -seed="$fuzz_seed" \
      -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$work/crashes/" "$work/corpus" "$root/tests/fuzz/corpus/$name" \
      >"$work/fuzz.log" 2>&1; then
    grep -E "^stat::number_of_executed_units|^#[0-9]+ +DONE" "$work/fuzz.log" || true
  else
    tail -n 60 "$work/fuzz.log"
    kept=$(find "$work/crashes" -type f | tr '\n' ' ')
    failures+=("fuzz_$name: ${kept:-no input kept} (log $work/fuzz.log)")
  fi
done
stage_done "fuzzing (${#fuzzers[@]} targets, $fuzz_seconds s each)"

echo
echo "sanitize: times: ${timings[*]/%/;}"
if [ ${#failures[@]} -ne 0 ]; then
  echo "sanitize: FAILED" >&2
  printf '  %s\n' "${failures[@]}" >&2
  exit 1
fi
echo "sanitize: clean"
