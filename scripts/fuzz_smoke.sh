#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, Clang with ASan + UBSan) into their own build directory and
# runs each from its committed seed corpus for a fixed number of inputs: the CI smoke run. New
# corpus entries go to a scratch directory, so the committed corpus stays as it is. Any crash,
# sanitizer report or broken property fails the script and leaves the input in $BUILD_DIR/crashes.
#   scripts/fuzz_smoke.sh                  500 000 link frames, 8 000 configs of each kind (≤ 3 min)
#   FUZZ_RUNS=10000000 scripts/fuzz_smoke.sh   the long run, every target (docs/fuzzing.md)
# The config targets also read fuzz/campaign/<target>, the long campaigns' merged corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz}
# The config targets run yaml-cpp, which allocates for every node: ~50× slower than the codec.
declare -A RUNS=([fuzz_link_codec]=${FUZZ_RUNS:-500000} [fuzz_config_load]=${FUZZ_RUNS:-8000}
  [fuzz_config_set]=${FUZZ_RUNS:-8000})
TARGETS=(fuzz_link_codec fuzz_config_load fuzz_config_set)
# Cheaper allocations (no allocation stacks, a small quarantine): the findings are the same.
export ASAN_OPTIONS=${ASAN_OPTIONS:-malloc_context_size=0:quarantine_size_mb=16}
# Warnings are errors in the GCC builds; Clang warns about some deliberate code there (branch-free
# `&` of booleans in the QP solver), so here they are only shown.
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang \
  -DFICTEL_FUZZ=ON -DFICTEL_BUILD_TESTS=OFF -DFICTEL_BUILD_BENCH=OFF -DFICTEL_WERROR=OFF >/dev/null
cmake --build "$BUILD_DIR" --parallel "$(nproc)" --target "${TARGETS[@]}"
mkdir -p "$BUILD_DIR/crashes"
for t in "${TARGETS[@]}"; do
  corpus=fuzz/corpus/${t#fuzz_}
  # The long campaigns' merged corpus (fuzz/campaign/, docs/fuzzing.md): every input of it runs
  # here first, under ASan + UBSan, before the fixed count of new ones.
  campaign=()
  [[ -d fuzz/campaign/${t#fuzz_} ]] && campaign=("fuzz/campaign/${t#fuzz_}")
  scratch="$BUILD_DIR/corpus/${t#fuzz_}"
  rm -rf "$scratch" && mkdir -p "$scratch"  # a fixed run: the same start every time
  start=$SECONDS
  # -max_len covers the largest frame and a generous config file; -rss_limit_mb catches runaway
  # allocation (yaml-cpp on deeply nested input) as a finding instead of stalling the machine.
  "$BUILD_DIR/fuzz/$t" "$scratch" "$corpus" "${campaign[@]}" -runs="${RUNS[$t]}" -max_len=4096 \
    -rss_limit_mb=1024 \
    -timeout=10 -artifact_prefix="$BUILD_DIR/crashes/$t-" -print_final_stats=1 \
    2>"$BUILD_DIR/$t.log" || { tail -40 "$BUILD_DIR/$t.log"; echo "fuzz_smoke: $t FAILED"; exit 1; }
  echo "fuzz_smoke: $t: ${RUNS[$t]} inputs in $((SECONDS - start)) s, corpus $(ls "$scratch" | wc -l) files"
done
