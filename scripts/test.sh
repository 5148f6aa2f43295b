#!/usr/bin/env bash
# Install dependencies, build, run every test, three at a time on this 2-core machine
# (CTEST_PARALLEL_LEVEL=N runs N at once). The tests that start several processes say so to
# ctest (PROCESSORS 2) and the GUI ones run alone (RUN_SERIAL); the third slot lets a short
# test run beside an MPI test, which spends much of its time starting pvbatch and its ranks.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd "${BUILD_DIR:-build}"
ctest --output-on-failure -j"${CTEST_PARALLEL_LEVEL:-3}"
