#!/usr/bin/env bash
# The viewer in a real X server (Xvfb): its window, captured from outside, shows the frame that
# whitted-render computes; a click prints the ray tree of that pixel; a drag orbits the camera
# (the same pixel then explains a different primary ray); resizing to 1x1 and back and a
# SIGTERM end in a clean exit.
set -euo pipefail
export XVFB_HELPERS="$(cd "$(dirname "$0")" && pwd)/xvfb_helpers.sh"
viewer=$1 render=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export SDL_RENDER_DRIVER=software
common=(--scene lab-demo --preset realtime --width 320 --height 240 --time 0.3)
"$render" "${common[@]}" --out expected.png >/dev/null

xvfb-run -a -s "-screen 0 320x240x24" bash -c '
  set -u
  source "$XVFB_HELPERS"
  "$0" "${@}" --paused --stats > viewer.log 2>&1 &
  pid=$!
  wid=$(find_window "^whitted - ") || true
  [ -n "$wid" ] || { echo "no viewer window appeared"; kill $pid; exit 1; }
  # A statistics line means a second of frames has been presented.
  wait_for "frames in" 1 || { kill $pid; exit 1; }
  import -window root shot.png
  xdotool mousemove 160 120 click 1
  wait_for "^pixel (160, 120)" 1 || { kill $pid; exit 1; }
  xdotool mousemove 100 120 mousedown 1 mousemove 120 120 mousemove 160 125 mousemove 220 130 mouseup 1
  sleep 0.3
  xdotool mousemove 160 120 click 1
  wait_for "^pixel (160, 120)" 2 || { kill $pid; exit 1; }
  xdotool windowsize "$wid" 1 1; sleep 0.5
  xdotool windowsize "$wid" 200 100; sleep 0.5
  kill -TERM $pid
  wait $pid
' "$viewer" "${common[@]}"

# The window shows the renderer's frame (8-bit rounding may differ by one level).
differing=$(compare -metric AE -fuzz 2% shot.png expected.png null: 2>&1 || true)
echo "pixels differing from whitted-render: $differing of 76800"
[ "${differing%%.*}" -lt 400 ] || { echo "the window does not show the frame"; exit 1; }

# Two clicks, two ray trees, with different primary rays because the drag orbited the camera.
trees=$(grep -c '^pixel (160, 120) of 320x240' viewer.log || true)
[ "$trees" -eq 2 ] || { echo "expected 2 ray trees, got $trees"; cat viewer.log; exit 1; }
# The tree's format (render/explain.hpp): a camera ray at depth 0 that hit, its light, its colour last.
grep -A1 '^primary ray  origin' viewer.log | grep -q '^  hit "' || { echo "no hit in the ray tree"; cat viewer.log; exit 1; }
grep -q '^  light 0 at .*: N.L ' viewer.log || { echo "no light in the ray tree"; exit 1; }
grep -q '^= colour (' viewer.log || { echo "no colour of the camera ray"; exit 1; }
first=$(grep -m1 'primary ray' viewer.log); second=$(grep 'primary ray' viewer.log | sed -n 2p)
[ "$first" != "$second" ] || { echo "the drag did not move the camera"; exit 1; }
echo "ok"
