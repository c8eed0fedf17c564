#!/usr/bin/env bash
# Fuzzes the scene-file loader with libFuzzer (Debian's clang-14; installed if missing), seeded
# with the example scenes and the kept corpus, under AddressSanitizer and UBSan. New inputs that
# add coverage are merged into tests/fuzz/corpus, which every build's tests replay.
#   tests/fuzz/run.sh [SECONDS=600] [extra libFuzzer flags]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-600}
shift || true
if ! command -v clang++-14 >/dev/null || [ ! -e /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a ]; then
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends clang-14 libclang-rt-14-dev libyaml-dev >/dev/null
fi
out=build/fuzz
mkdir -p "$out/new" "$out/seed"
clang++-14 -std=c++20 -O1 -g -fno-omit-frame-pointer -ffp-contract=off -fsanitize=fuzzer,address,undefined \
  -fno-sanitize-recover=all -Iinclude tests/fuzz/scene_file_fuzz.cpp -lyaml -o "$out/scene_file_fuzz"
cp examples/scenes/*.yaml tests/fuzz/corpus/* "$out/seed/" 2>/dev/null || true
# One worker, so the other core stays free; inputs up to 4 KiB, each given 5 s at most.
"$out/scene_file_fuzz" "$out/new" "$out/seed" -dict=tests/fuzz/scene.dict -max_len=4096 -timeout=5 -rss_limit_mb=2048 \
  -max_total_time="$seconds" -print_final_stats=1 "$@" 2>&1 | tee "$out/fuzz.log" | grep -E "^#[0-9]+.*(NEW|pulse)|ERROR|SUMMARY|stat::" || true
# Keep what adds coverage to the corpus that is already there.
"$out/scene_file_fuzz" -merge=1 tests/fuzz/corpus "$out/new" "$out/seed" -dict=tests/fuzz/scene.dict >/dev/null 2>&1
echo "fuzz: $(ls tests/fuzz/corpus | wc -l) inputs in tests/fuzz/corpus; log: $out/fuzz.log"
