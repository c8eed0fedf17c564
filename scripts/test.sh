#!/usr/bin/env bash
# The whole test suite: installs what is missing, then configures, builds and tests the release
# builds (Clang and GCC) and the sanitizer (ASan + UBSan) build. Each build is incremental after
# the first run.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
jobs=$(nproc)
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$jobs}
export CTEST_PARALLEL_LEVEL=${CTEST_PARALLEL_LEVEL:-$jobs}
# release: Clang -O3 for this CPU, everything (the programs, the benchmarks, both scalars);
# release-gcc: GCC -O3 for this CPU, the test binaries (the headers must hold under both
# compilers' optimisers); sanitize: GCC with ASan + UBSan, the test binaries for float.
for preset in release release-gcc sanitize; do
  echo "== ${preset}"
  cmake --workflow --preset "${preset}"
done
