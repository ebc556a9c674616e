#!/usr/bin/env bash
# One command for a newcomer on Debian 12 (bookworm): installs the build
# dependencies, builds nicemesh (Release, into build/) and meshes the bundled
# example into out/.
#
#   bash tools/setup.sh
#
# Runs apt-get directly as root, through sudo otherwise. Set
# NICEMESH_SKIP_APT=1 to skip the package installation.
set -euo pipefail

cd "$(dirname "$0")/.."
root=$(pwd)

# Keep this list identical to the one in .ci/run.
packages=(build-essential cmake pkg-config libgmp-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev gmsh
  clang-14 libclang-rt-14-dev)

if [[ "${NICEMESH_SKIP_APT:-0}" != 1 ]]; then
  if [[ $(id -u) -eq 0 ]]; then
    sudo=()
  elif command -v sudo >/dev/null; then
    sudo=(sudo)
  else
    echo "setup: not root and no sudo; install these packages yourself: ${packages[*]}" >&2
    exit 1
  fi
  echo "setup: installing ${packages[*]}"
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y "${packages[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
echo "setup: building Release into build/"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"

mkdir -p out
example=examples/l-shape-with-holes.poly
echo "setup: meshing $example"
./build/nicemesh mesh "$example" -o out/example --format node,svg,json

echo
echo "setup: done."
echo "  tool:    $root/build/nicemesh   (try: build/nicemesh --help)"
echo "  mesh:    $root/out/example.node, $root/out/example.ele, $root/out/example.poly"
echo "  picture: $root/out/example.svg"
echo "  report:  $root/out/example.json"
echo "  tests:   bash tools/run-tests.sh"
