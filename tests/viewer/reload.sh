#!/usr/bin/env bash
# Live reload under Xvfb: the viewer shows a scene file, picks up an edit (the sky turns red),
# keeps the last good scene when the file breaks (the error in the title and on stderr, with its
# line and column), and reloads once the file is fixed.
set -euo pipefail
export XVFB_HELPERS="$(cd "$(dirname "$0")" && pwd)/xvfb_helpers.sh"
viewer=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export SDL_RENDER_DRIVER=software
# ./scene COLOUR KEY writes the scene with that background, and KEY for the light's position (a
# typo breaks it). A script, not a function: xvfb-run's sh would not pass a function on.
cat > scene <<'SCRIPT'
#!/usr/bin/env bash
cat > scene.tmp <<YAML
camera: {target: [0, 0, 1], yaw: -1.2, pitch: 0.1, distance: 6}
background: $1
lights:
  - {$2: [4, -5, 8]}
objects:
  - {shape: {sphere: {centre: [0, 0, 1], radius: 1}}, material: {phong: {diffuse: [0.2, 0.8, 0.2]}}}
  - {shape: {plane: {normal: [0, 0, 1]}}, material: {phong: {diffuse: 0.5}}}
YAML
mv scene.tmp scene.yaml  # one rename: the viewer never reads half a file
SCRIPT
chmod +x scene
./scene "[0.1, 0.2, 0.9]" position

xvfb-run -a -s "-screen 0 320x240x24" bash -c '
  set -u
  source "$XVFB_HELPERS"
  sky() { import -window "$wid" -crop 1x1+5+5 txt:- | tail -n 1; }
  "$0" --scene scene.yaml --width 160 --height 120 --stats > viewer.log 2>&1 &
  pid=$!
  wid=$(find_window "scene.yaml") || true
  [ -n "$wid" ] || { echo "no viewer window appeared"; cat viewer.log; kill $pid; exit 1; }
  wait_for "frames in" 1 || { kill $pid; exit 1; }
  sky > sky-blue.txt
  ./scene "[0.9, 0.1, 0.1]" position
  wait_for "scene.yaml reloaded" 1 || { kill $pid; exit 1; }
  sleep 1
  sky > sky-red.txt
  ./scene "[0.1, 0.9, 0.1]" positon
  wait_for "keeping the last good scene" 1 || { kill $pid; exit 1; }
  sleep 1
  xdotool getwindowname "$wid" > title-broken.txt
  sky > sky-kept.txt
  ./scene "[0.1, 0.9, 0.1]" position
  wait_for "scene.yaml reloaded" 2 || { kill $pid; exit 1; }
  sleep 1
  xdotool getwindowname "$wid" > title-fixed.txt
  kill -TERM $pid
  wait $pid
' "$viewer"
cat sky-blue.txt sky-red.txt sky-kept.txt
red() { sed -E 's/.*\(([0-9]+),([0-9]+),([0-9]+)\).*/\1 \3/' "$1"; }
read -r r b < <(red sky-blue.txt); [ "$b" -gt "$r" ] || { echo "the sky is not blue at first"; exit 1; }
read -r r b < <(red sky-red.txt); [ "$r" -gt "$b" ] || { echo "the edit did not reach the window"; exit 1; }
read -r r b < <(red sky-kept.txt); [ "$r" -gt "$b" ] || { echo "a broken file replaced the last good scene"; exit 1; }
grep -q "scene.yaml:4:6: lights\[0\].positon is not a known key (did you mean 'position'?" viewer.log ||
  { echo "the error on stderr lacks file, line and column"; cat viewer.log; exit 1; }
grep -q "^scene.yaml:4:6: lights\[0\].positon is not a known key.* - last good scene shown - whitted - scene.yaml" title-broken.txt ||
  { echo "the title does not show the error: $(cat title-broken.txt)"; exit 1; }
grep -q "^whitted - scene.yaml" title-fixed.txt || { echo "the error stayed in the title: $(cat title-fixed.txt)"; exit 1; }
echo ok
