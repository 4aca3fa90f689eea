#!/usr/bin/env bash
# Runs the whole test suite (unit, property and closed-loop simulation tests) on an existing build.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)" "$@"
