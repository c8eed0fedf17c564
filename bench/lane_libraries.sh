#!/usr/bin/env bash
# bench/lane_libraries.cpp's frame-shaped kernel with the packets of whitted's two backends, of
# xsimd and of Highway (Debian's libxsimd-dev and libhwy-dev, needed for this measurement only),
# each built for baseline x86-64 and for this CPU, run interleaved: ROUNDS rounds, each running
# every build once for REPEATS frames; per build the median over rounds of each run's median.
#
#   bench/lane_libraries.sh [ROUNDS] [REPEATS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "${here}/median.sh"
rounds=${1:-7} repeats=${2:-15}
out=$(mktemp -d)
trap 'rm -rf "${out}"' EXIT
flags=(-std=c++20 -O3 -ffp-contract=off -I"${here}/../include" "${here}/lane_libraries.cpp")
declare -A build=(
  [std-simd]="g++ -fno-tree-slp-vectorize"
  [portable-gcc]="g++ -fno-tree-slp-vectorize -DWHITTED_LANES_PORTABLE"
  [portable-libc++]="clang++ -stdlib=libc++"
  [arrays-libc++]="clang++ -stdlib=libc++ -DWHITTED_LANES_ARRAY_VECTORS"
  [xsimd]="g++ -fno-tree-slp-vectorize -DLANES_XSIMD"
  [highway]="g++ -fno-tree-slp-vectorize -DLANES_HIGHWAY"
)
names=(std-simd portable-gcc portable-libc++ arrays-libc++ xsimd highway)
for march in x86-64 native; do
  for name in "${names[@]}"; do
    # shellcheck disable=SC2086 # the compiler and its flags, split on purpose
    ${build[${name}]} -march="${march}" "${flags[@]}" -o "${out}/${name}-${march}"
  done
done
declare -A label=()
echo "CPU: $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
for march in x86-64 native; do
  declare -A times=()
  for ((r = 0; r < rounds; ++r)); do
    for name in "${names[@]}"; do
      line=$("${out}/${name}-${march}" "${repeats}")
      times[${name}]+="$(sed -n 's/.*: \([0-9.]*\) ms.*/\1/p' <<<"${line}") "
      label[${name}]=$(sed "s/: [0-9.]* ms.*//" <<<"${line}")
    done
  done
  echo "-march=${march}"
  base=$(median ${times[std-simd]})
  for name in "${names[@]}"; do
    # shellcheck disable=SC2086 # the list of times
    m=$(median ${times[${name}]})
    printf '  %-16s %-46s %8.3f ms  %6.3f × std-simd\n' "${name}" "${label[${name}]}" "${m}" \
      "$(awk -v a="${m}" -v b="${base}" 'BEGIN { print a / b }')"
  done
  unset times
done
