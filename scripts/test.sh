#!/usr/bin/env bash
# Install dependencies, build, run every test, two at a time (CTEST_PARALLEL_LEVEL=N runs N
# at once; the tests that start several processes or a GUI say so to ctest: PROCESSORS,
# RUN_SERIAL). Three at a time on the 2 cores measured slower: docs/results.md, "Test suite
# and CI run times".
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd "${BUILD_DIR:-build}"
ctest --output-on-failure -j"${CTEST_PARALLEL_LEVEL:-2}"
