#!/usr/bin/env bash
# The whole test suite: installs what is missing, then configures, builds and tests the release
# and the sanitizer (ASan + UBSan) builds. Each build is incremental after the first run.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
jobs=$(nproc)
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$jobs}
export CTEST_PARALLEL_LEVEL=${CTEST_PARALLEL_LEVEL:-$jobs}
for preset in release sanitize; do
  echo "== ${preset}"
  cmake --workflow --preset "${preset}"
done
