#!/usr/bin/env bash
# The benchmark command of the README:
#
#   bash tools/bench.sh
#
# Builds Release with the benchmarks into build/ (or reuses that tree) and
# runs build/nicemesh_bench (>= 1e6 triangles: throughput, peak memory,
# per-stage times) and build/nicemesh_bench --sizes (linearity). If the engine
# cannot mesh the default domain (20 holes at non-dyadic coordinates), it
# says so and measures the same holes rounded to integer coordinates instead.
# NICEMESH_BUILD_DIR moves the build tree; NICEMESH_JOBS sets the build
# parallelism (default 2). Run it on an otherwise idle machine: the numbers
# are wall-clock times.
set -uo pipefail

cd "$(dirname "$0")/.." || exit 2
dir=${NICEMESH_BUILD_DIR:-build}
jobs=${NICEMESH_JOBS:-2}

echo "=== bench: configure + build (Release, NICEMESH_BUILD_BENCH=ON) in $dir/"
if ! cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DNICEMESH_BUILD_BENCH=ON >/dev/null ||
  ! cmake --build "$dir" -j"$jobs" --target nicemesh_bench nicemesh_micro_bench; then
  echo "=== bench: BUILD FAILED"
  exit 2
fi
build_type=$(grep -E '^CMAKE_BUILD_TYPE:' "$dir/CMakeCache.txt" | cut -d= -f2)
echo "=== bench: build type $build_type, $(nproc) cores, $(uname -srm)"

status=0
# run_bench TITLE ARGS...: the default domain first, the integer variant if
# the engine throws on it.
run_bench() {
  local title=$1
  shift
  echo
  echo "=== bench: $title"
  if ! "$dir/nicemesh_bench" "$@"; then
    status=1
    echo
    echo "=== bench: the engine failed on the default domain (message above);"
    echo "=== bench: $title with --domain holes20-integer instead"
    "$dir/nicemesh_bench" --domain holes20-integer "$@" || echo "=== bench: that failed too"
  fi
}

run_bench "nicemesh_bench (>= 1e6 triangles, 3 runs)"
run_bench "nicemesh_bench --sizes (linearity)" --sizes

echo
if [[ $status -eq 0 ]]; then
  echo "=== bench: done"
else
  echo "=== bench: done; the default domain did not mesh (see above)"
fi
exit $status
