#!/usr/bin/env bash
# Install dependencies, build, run every test. CTEST_PARALLEL_LEVEL=N runs N at once.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd "${BUILD_DIR:-build}"
ctest --output-on-failure
