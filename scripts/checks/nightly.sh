#!/usr/bin/env bash
# The long checks that do not fit CI's time: the property-based run on 10,000 seeds of each
# kind (scripts/checks/property-test.sh), then the sanitizer build's tests and the fuzz
# targets for FUZZ_SECONDS (default 1800) instead of CI's 60. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/install-deps.sh
bash scripts/build.sh
bash scripts/checks/property-test.sh "${PROPERTY_SEEDS:-10000}"
bash scripts/checks/sanitize.sh
FUZZ_SECONDS=${FUZZ_SECONDS:-1800} bash scripts/checks/fuzz.sh
