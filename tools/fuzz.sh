#!/usr/bin/env bash
# Fuzzing with libFuzzer (clang-14, AddressSanitizer + UBSan):
#
#   bash tools/fuzz.sh [SECONDS]     fuzz each target for SECONDS (default 300)
#   bash tools/fuzz.sh --replay      run each target once over its seed corpus
#                                     (what tools/run-tests.sh does)
#
# Targets (fuzz/): fuzz_read_domain (every input reader and the validation on
# arbitrary bytes: a typed error or a domain, nothing else) and
# fuzz_mesh_engine (small domains with holes through the whole engine: a mesh
# the exact checker accepts with every Steiner angle >= 20 degrees, or a typed
# refusal). Crashes, hangs (over -timeout seconds) and sanitizer reports are
# written to build-fuzz/artifacts/ and make the script exit non-zero; replay
# one with `build-fuzz/fuzz_mesh_engine FILE` (NICEMESH_FUZZ_VERBOSE=1 prints
# the outcome of each input). New inputs that raise coverage go to
# build-fuzz/corpus/; copy the interesting ones into fuzz/corpus/ to keep them.
set -uo pipefail

cd "$(dirname "$0")/.." || exit 2
mode=fuzz
seconds=300
if [[ ${1:-} == --replay ]]; then mode=replay; elif [[ -n ${1:-} ]]; then seconds=$1; fi
dir=${NICEMESH_FUZZ_BUILD_DIR:-build-fuzz}
jobs=${NICEMESH_JOBS:-2}

cxx=$(command -v clang++-14 || command -v clang++ || true)
if [[ -z $cxx ]]; then
  echo "fuzz: clang++ not found (apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 2
fi
if ! CXX=$cxx cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNICEMESH_BUILD_FUZZERS=ON \
  -DNICEMESH_SANITIZE=address,undefined -DNICEMESH_BUILD_TESTS=OFF -DNICEMESH_BUILD_BENCH=OFF >/dev/null ||
  ! cmake --build "$dir" -j"$jobs" --target fuzz_read_domain fuzz_mesh_engine; then
  echo "fuzz: BUILD FAILED" >&2
  exit 1
fi

# The readers' seeds: the repository's bad inputs and examples, each behind
# the byte that selects its reader (fuzz_read_domain.cpp's extension list).
seeds_read="$dir/seeds/read_domain"
rm -rf "$seeds_read"
mkdir -p "$seeds_read" "$dir/corpus/fuzz_read_domain" "$dir/corpus/fuzz_mesh_engine" "$dir/artifacts"
exts=(poly node json geojson dat msh txt)
for f in tests/data/bad/* tests/data/refused/* examples/*; do
  ext=${f##*.}
  for i in "${!exts[@]}"; do
    if [[ ${exts[$i]} == "$ext" ]]; then
      { printf "\\x$(printf %02x "$i")"; cat "$f"; } >"$seeds_read/$(basename "$f")"
    fi
  done
done

export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
# run TARGET TIMEOUT MAX_LEN SEED_DIR
run() {
  local target=$1 timeout=$2 max_len=$3 seeds=$4
  local args=(-timeout="$timeout" -rss_limit_mb=6000 -max_len="$max_len" -artifact_prefix="$dir/artifacts/$target-")
  echo "=== fuzz: $target ($mode)"
  if [[ $mode == replay ]]; then
    # -runs=0: every seed once (the corpus as a regression test), no mutation.
    "$dir/$target" "${args[@]}" -runs=0 "$seeds" 2>&1 | tail -n 3
  else
    # Fork mode: a slow input is written as a timeout artifact and the
    # fuzzing goes on (libFuzzer's -ignore_timeouts); a crash stops it.
    "$dir/$target" "${args[@]}" -fork=1 -ignore_timeouts=1 -max_total_time="$seconds" \
      "$dir/corpus/$target" "$seeds" 2>&1 | grep -E "^(#|==|SUMMARY|INFO: Seed)|DONE" | tail -n 12
  fi
  local rc=${PIPESTATUS[0]}
  if [[ $rc -ne 0 ]]; then
    echo "=== fuzz: $target FAILED (exit $rc; see $dir/artifacts/)"
    status=1
  else
    echo "=== fuzz: $target passed"
  fi
}
run fuzz_read_domain 10 4096 "$seeds_read"
run fuzz_mesh_engine 60 160 fuzz/corpus/mesh_engine
# Timeouts do not stop a fork-mode run; they are failures all the same.
found=$(find "$dir/artifacts" -type f -newer "$seeds_read" \( -name '*crash-*' -o -name '*timeout-*' -o -name '*leak-*' -o -name '*oom-*' \) | sort)
if [[ -n $found ]]; then
  echo "=== fuzz: artifacts of this run:"
  echo "$found"
  status=1
fi
exit $status
