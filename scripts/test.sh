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
# compilers' optimisers); sanitize: Clang with ASan + UBSan, the test binaries for float;
# libcxx: the core tests with Clang and libc++ (the portable lane backend), float;
# aarch64: the core tests cross-compiled by GCC for AArch64 (NEON lanes), run under qemu-user,
# float. The last two also compare the lab's pictures with the host's x86-64 build.
# A build directory whose cache was made with another compiler than its preset names (the
# release build was GCC's before Clang's): CMake would delete that cache itself and configure
# again without the preset's variables (no build type, no sanitizer flags), so it goes first.
drop_cache_of_other_compiler() {
  local cache="build/$1/CMakeCache.txt" want have
  [ -f "$cache" ] || return 0
  want=$(cmake --preset "$1" -N 2>/dev/null | sed -n 's/^ *CMAKE_CXX_COMPILER="\(.*\)"$/\1/p')
  have=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")
  [ -n "$want" ] && [ -n "$have" ] || return 0
  if [ "$(command -v "$want")" != "$(command -v "$have")" ]; then
    echo "test.sh: build/$1 was configured with $have, its preset names $want: configuring it afresh" >&2
    rm -rf "$cache" "build/$1/CMakeFiles"
  fi
}
for preset in release release-gcc sanitize libcxx aarch64; do
  echo "== ${preset}"
  drop_cache_of_other_compiler "${preset}"
  cmake --workflow --preset "${preset}"
done
