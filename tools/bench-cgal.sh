#!/usr/bin/env bash
# nicemesh against CGAL's 2D Delaunay mesher (optional; needs libcgal-dev):
#
#   bash tools/bench-cgal.sh
#
# Configures Release with NICEMESH_BUILD_BENCH=ON and NICEMESH_WITH_CGAL=ON
# into build/ (or reuses that tree), builds nicemesh_cgal_compare and runs
# its two modes: triangle counts at default options on the rectilinear
# CG:SHOP 2025 instances and examples/*.poly (median ratio ours/CGAL), then
# throughput on the holes20 benchmark domain (--speed, >= 1e6 triangles).
# NICEMESH_BUILD_DIR moves the build tree; NICEMESH_JOBS sets the build
# parallelism (default 2). Run it on an otherwise idle machine: the numbers
# are wall-clock times. Exit 2: CGAL missing or the build failed; exit 1: a
# mesher failed on some input (see the "failure:" lines).
set -uo pipefail

cd "$(dirname "$0")/.." || exit 2
dir=${NICEMESH_BUILD_DIR:-build}
jobs=${NICEMESH_JOBS:-2}

echo "=== bench-cgal: configure + build (Release, NICEMESH_BUILD_BENCH=ON, NICEMESH_WITH_CGAL=ON) in $dir/"
if ! cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DNICEMESH_BUILD_BENCH=ON -DNICEMESH_WITH_CGAL=ON >/dev/null; then
  echo "=== bench-cgal: CONFIGURE FAILED"
  exit 2
fi
# find_package(CGAL QUIET) leaves CGAL_DIR-NOTFOUND in the cache when CGAL is
# missing; bench/CMakeLists.txt then skips the target.
if ! grep -q '^CGAL_DIR:PATH=' "$dir/CMakeCache.txt" || grep -q '^CGAL_DIR:PATH=.*NOTFOUND' "$dir/CMakeCache.txt"; then
  echo "=== bench-cgal: CMake did not find CGAL; install it with: sudo apt-get install libcgal-dev"
  exit 2
fi
if ! cmake --build "$dir" -j"$jobs" --target nicemesh_cgal_compare; then
  echo "=== bench-cgal: BUILD FAILED"
  exit 2
fi
build_type=$(grep -E '^CMAKE_BUILD_TYPE:' "$dir/CMakeCache.txt" | cut -d= -f2)
echo "=== bench-cgal: build type $build_type, $(nproc) cores, $(uname -srm)"

status=0
echo
echo "=== bench-cgal: triangle counts at default options (nicemesh_cgal_compare)"
"$dir/nicemesh_cgal_compare" || status=1
echo
echo "=== bench-cgal: throughput on holes20 (nicemesh_cgal_compare --speed)"
"$dir/nicemesh_cgal_compare" --speed || status=1

echo
if [[ $status -eq 0 ]]; then
  echo "=== bench-cgal: done"
else
  echo "=== bench-cgal: done; a mesher failed somewhere (see above)"
fi
exit $status
