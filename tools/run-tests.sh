#!/usr/bin/env bash
# The test command of the README:
#
#   bash tools/run-tests.sh
#
# 1. Release build in build/, ctest there.
# 2. AddressSanitizer + UndefinedBehaviorSanitizer build (RelWithDebInfo) in
#    build-asan/, ctest there.
# 3. The libFuzzer targets (clang, AddressSanitizer + UBSan) built in
#    build-fuzz/ and run once over their seed corpora (tools/fuzz.sh
#    --replay): each target counts as one test.
# Ends with "tests: N passed, N failed" over the three runs and exits
# non-zero if any build or test failed. NICEMESH_JOBS sets the parallelism
# (default 2); NICEMESH_BUILD_DIR / NICEMESH_ASAN_BUILD_DIR /
# NICEMESH_FUZZ_BUILD_DIR move the build trees.
set -uo pipefail

cd "$(dirname "$0")/.." || exit 2
jobs=${NICEMESH_JOBS:-2}
total_passed=0
total_failed=0
status=0

# run_suite NAME BUILD_DIR CMAKE_ARGS...
run_suite() {
  local name=$1 dir=$2
  shift 2
  echo "=== $name: configure + build in $dir/"
  if ! cmake -S . -B "$dir" "$@" || ! cmake --build "$dir" -j"$jobs"; then
    echo "=== $name: BUILD FAILED"
    total_failed=$((total_failed + 1))
    status=1
    return
  fi
  echo "=== $name: ctest"
  local log
  log=$(mktemp)
  ctest --test-dir "$dir" --output-on-failure -j"$jobs" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  # ctest's summary: "NN% tests passed, F tests failed out of T".
  local summary
  summary=$(grep -Eo '[0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1)
  rm -f "$log"
  if [[ -z $summary ]]; then
    echo "=== $name: no ctest summary (no tests found?)"
    total_failed=$((total_failed + 1))
    status=1
    return
  fi
  local failed total
  failed=$(awk '{print $1}' <<<"$summary")
  total=$(awk '{print $NF}' <<<"$summary")
  total_passed=$((total_passed + total - failed))
  total_failed=$((total_failed + failed))
  if [[ $rc -ne 0 || $failed -ne 0 ]]; then status=1; fi
  echo "=== $name: $((total - failed)) passed, $failed failed"
}

run_suite release "${NICEMESH_BUILD_DIR:-build}" -DCMAKE_BUILD_TYPE=Release

export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
run_suite sanitizers "${NICEMESH_ASAN_BUILD_DIR:-build-asan}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DNICEMESH_SANITIZE=address,undefined -DNICEMESH_BUILD_BENCH=OFF

echo "=== fuzz replay: build in ${NICEMESH_FUZZ_BUILD_DIR:-build-fuzz}/, each target over its seeds"
fuzz_log=$(mktemp)
bash tools/fuzz.sh --replay 2>&1 | tee "$fuzz_log"
fuzz_rc=${PIPESTATUS[0]}
fuzz_passed=$(grep -c '^=== fuzz: .* passed$' "$fuzz_log")
fuzz_failed=$(grep -c '^=== fuzz: .* FAILED' "$fuzz_log")
rm -f "$fuzz_log"
if [[ $fuzz_rc -ne 0 && $fuzz_failed -eq 0 ]]; then fuzz_failed=1; fi  # the build, or clang missing
total_passed=$((total_passed + fuzz_passed))
total_failed=$((total_failed + fuzz_failed))
if [[ $fuzz_rc -ne 0 ]]; then status=1; fi
echo "=== fuzz replay: $fuzz_passed passed, $fuzz_failed failed"

echo "tests: $total_passed passed, $total_failed failed"
exit $status
