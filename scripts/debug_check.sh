#!/usr/bin/env bash
# A second build with assertions on (no NDEBUG: Eigen checks every index, size and aliasing it can)
# that runs the fast labelled subset: unit, property, maros and layers tests. The closed-loop
# simulation tests run in the Release build only (they would take ~10× longer here).
#   scripts/debug_check.sh        build into ./build-debug and run the subset
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${DEBUG_BUILD_DIR:-build-debug}
# -O1 keeps the suite fast; the assertions depend on NDEBUG, not on the optimisation level. GCC 12
# at -O1 reports -Wnull-dereference inside libstdc++'s std::string (a false positive the Release
# build does not show): a warning there, not an error.
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-g -O1 -Wno-error=null-dereference" \
  -DFICTEL_WERROR=ON -DFICTEL_BUILD_BENCH=OFF
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)" -L 'unit|property|maros|layers'
