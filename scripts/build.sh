#!/usr/bin/env bash
# Configure and build (Release) into ./build, or into $BUILD_DIR if set.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"${JOBS:-2}"
