#!/usr/bin/env bash
# A package build's whitted-render (built without WHITTED_NATIVE: the launcher picks the widest
# x86-64 level this CPU has) against a native build's, interleaved in one run: per scene, ROUNDS
# rounds of FRAMES frames from each build in turn; per build the median over rounds of each
# round's median frame, and their ratio.
#
#   bench/lane_dispatch.sh PACKAGE_RENDER NATIVE_RENDER [ROUNDS] [FRAMES] [extra flags...]
#   e.g. bench/lane_dispatch.sh /tmp/pkg/examples/render/whitted-render \
#            build/release/examples/render/whitted-render 5 20 --preset realtime
set -euo pipefail
here=$(dirname "$0")
source "${here}/median.sh"
package=$1 native=$2 rounds=${3:-5} frames=${4:-20}
shift $(($# < 4 ? $# : 4))
out=$(mktemp -d)
trap 'rm -rf "${out}"' EXIT
echo "package: $("${package}" --version | tail -1)"
echo "native:  $("${native}" --version | tail -1)"
# Median render time (ms) of one run of FRAMES frames.
run() {
  "$1" --scene "$2" --width 640 --height 480 --frame-range "0:$((frames - 1))" --out "${out}/f-%03d.exr" --quiet "${@:3}" |
    sed -n 's/.* in \([0-9.]*\) ms ->.*/\1/p' | { mapfile -t ms; median "${ms[@]}"; }
}
printf '%-10s %12s %12s %8s\n' scene "package ms" "native ms" ratio
for scene in lab-demo lab-glass lab-full; do
  p=() n=()
  for ((r = 0; r < rounds; ++r)); do
    p+=("$(run "${package}" "${scene}" "$@")")
    n+=("$(run "${native}" "${scene}" "$@")")
  done
  mp=$(median "${p[@]}") mn=$(median "${n[@]}")
  printf '%-10s %12.2f %12.2f %8.3f\n' "${scene}" "${mp}" "${mn}" "$(awk -v a="${mp}" -v b="${mn}" 'BEGIN { print a / b }')"
done
