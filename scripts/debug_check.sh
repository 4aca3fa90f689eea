#!/usr/bin/env bash
# A second build with assertions on (no NDEBUG: Eigen checks every index, size and aliasing it can),
# with DEBUG_SANITIZE=1 also AddressSanitizer + UndefinedBehaviorSanitizer (any report fails the
# test), running the fast labelled subset: unit, property, maros and layers tests. CI runs it with
# the sanitizers (18 min from scratch on 2 cores, docs/fuzzing.md). The closed-loop simulation
# tests run in the Release build only (under the sanitizers they would take far longer than CI
# allows).
#   scripts/debug_check.sh                 build into ./build-debug and run the subset
#   DEBUG_LABELS='.*' scripts/debug_check.sh   every label
#   DEBUG_SANITIZE=1 DEBUG_BUILD_DIR=build-asan scripts/debug_check.sh   with ASan + UBSan
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${DEBUG_BUILD_DIR:-build-debug}
LABELS=${DEBUG_LABELS:-unit|property|maros|layers}
SAN=""
if [ "${DEBUG_SANITIZE:-0}" = 1 ]; then
  SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
fi
# -O1 keeps the suite fast; the assertions depend on NDEBUG, not on the optimisation level. GCC 12
# at -O1 reports -Wnull-dereference inside libstdc++'s std::string (a false positive the Release
# build does not show): a warning there, not an error. The sanitizers make GCC 12 report
# -Wmaybe-uninitialized inside libstdc++'s <regex> (std::function copies in tests/layers): the
# same.
# Only the executables of the labels run are built, with -g1 (line tables: a report's stack still
# names file and line): with full debug info and every executable the tree took 11 GB, more than
# CI's disk had free.
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-g1 -O1 $SAN -Wno-error=null-dereference -Wno-error=maybe-uninitialized" \
  -DCMAKE_EXE_LINKER_FLAGS="$SAN" -DCMAKE_SHARED_LINKER_FLAGS="$SAN" \
  -DFICTEL_WERROR=ON -DFICTEL_BUILD_BENCH=OFF -DFICTEL_TEST_LABELS="$LABELS"
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
# Every report aborts the test that caused it, with a stack trace.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)" -L "$LABELS"
