#!/usr/bin/env bash
# The lab's fixed scenes at 640×480, rendered by whitted-lab-pictures (tests/portable/) as built
# by several toolchains or lane backends, interleaved: ROUNDS rounds, each running every build
# once for FRAMES frames per scene; per build and scene the median over rounds of each run's
# median frame, and its ratio to the first build's.
#
#   bench/lane_backends.sh ROUNDS FRAMES LAB_PICTURES...
#   e.g. bench/lane_backends.sh 5 9 build/release/tests/whitted-lab-pictures-dispatch-x86-64-v3 \
#            build/libcxx/tests/whitted-lab-pictures
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "${here}/median.sh"
rounds=$1 frames=$2
shift 2
builds=("$@")
declare -A times=() lanes=()
scenes=()
echo "CPU: $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
for ((r = 0; r < rounds; ++r)); do
  for ((b = 0; b < ${#builds[@]}; ++b)); do
    while IFS= read -r line; do
      case ${line} in
        lanes:*) lanes[${b}]=${line#lanes: } ;;
        *": "*" ms")
          scene=${line%%:*} ms=${line#*: }
          ms=${ms% ms}
          times[${b},${scene}]+="${ms} "
          ((r == 0 && b == 0)) && scenes+=("${scene}")
          ;;
      esac
    done < <("${builds[b]}" time "${frames}")
  done
done
for ((b = 0; b < ${#builds[@]}; ++b)); do
  echo "build ${b}: ${builds[b]} (${lanes[${b}]})"
done
printf '%-12s' scene
for ((b = 0; b < ${#builds[@]}; ++b)); do printf ' %10s %7s' "build ${b}" ratio; done
echo
for scene in "${scenes[@]}"; do
  printf '%-12s' "${scene}"
  # shellcheck disable=SC2086 # the lists of times
  first=$(median ${times[0,${scene}]})
  for ((b = 0; b < ${#builds[@]}; ++b)); do
    # shellcheck disable=SC2086
    m=$(median ${times[${b},${scene}]})
    printf ' %8.2f ms %7.3f' "${m}" "$(awk -v a="${m}" -v b="${first}" 'BEGIN { print a / b }')"
  done
  echo
done
