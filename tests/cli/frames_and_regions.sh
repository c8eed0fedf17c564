#!/usr/bin/env bash
# whitted-render beyond one image: a frame range equals one render per frame at time k / fps,
# --skip-existing leaves existing frames, four regions pasted together equal one full render
# bit for bit (each an EXR whose data window is the region inside the full display window), and
# the progress line appears on a terminal only.
# Usage: frames_and_regions.sh WHITTED_RENDER IDIFF OIIOTOOL IINFO WORK_DIR
set -uo pipefail
render=$1
IDIFF=$2
source "$(dirname "$0")/../lib/checks.sh"
oiiotool=$3
iinfo=$4
work=$5

rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
small=(--preset realtime --width 160 --height 120)

# --- Frames 1, 3, 5 at 12.5 fps: each the scene at time k / 12.5. ------------------------------
if "$render" "${small[@]}" --frame-range 1:5:2 --fps 12.5 --out frame-%03d.png >frames.txt 2>err.txt; then
  ls frame-*.png > listed.txt
  if [ "$(cat listed.txt | tr '\n' ' ')" != "frame-001.png frame-003.png frame-005.png " ]; then
    fail "frame range 1:5:2 wrote $(cat listed.txt | tr '\n' ' ')"
  fi
  for k in 1 3 5; do
    time=$(awk -v k=$k 'BEGIN { printf "%.17g", k / 12.5 }')
    "$render" "${small[@]}" --time "$time" --out "single-$k.png" >/dev/null 2>&1 || fail "single render at $time"
    if same_image "frame-00$k.png" "single-$k.png"; then pass "frame $k equals the render at time $time"
    else fail "frame $k differs from the render at time $time"; fi
  done
  if ! same_image frame-001.png frame-005.png; then pass "the scene moves between frames"
  else fail "frames 1 and 5 are the same image: the scene did not move"; fi
else
  fail "frame range: $(cat err.txt)"
fi

# --- Behind Embree (whose BVH is rebuilt per frame): the same frames. ---------------------------
if "$render" "${small[@]}" --accel embree --frame-range 1:5:4 --fps 12.5 --out embree-%d.png >/dev/null 2>err.txt; then
  if same_image embree-1.png single-1.png && same_image embree-5.png single-5.png; then
    pass "frames traced through Embree equal the brute-force frames"
  else fail "Embree frames differ from the brute-force frames"; fi
elif grep -q "built without Embree" err.txt; then
  echo "SKIPPED (Embree frames): $(cat err.txt)"
else
  fail "Embree frames: $(cat err.txt)"
fi

# --- --skip-existing: an existing frame is left as it is, the others are written. -------------
rm -f frame-001.png frame-005.png
echo "an existing frame" > frame-003.png
if "$render" "${small[@]}" --frame-range 1:5:2 --fps 12.5 --skip-existing --out frame-%03d.png >skip.txt 2>err.txt; then
  if [ "$(cat frame-003.png)" != "an existing frame" ]; then fail "--skip-existing rewrote frame 3"
  elif ! same_image frame-001.png single-1.png || ! same_image frame-005.png single-5.png; then
    fail "--skip-existing did not write frames 1 and 5"
  elif ! grep -q "frame 3: frame-003.png exists, skipped" skip.txt; then fail "--skip-existing does not say what it skipped"
  else pass "--skip-existing leaves frame 3, writes 1 and 5"; fi
else
  fail "--skip-existing: $(cat err.txt)"
fi

# --- Four regions of unequal, unaligned sizes pasted together: the full render, bit for bit. -----
picture=(--scene lab-glass --width 203 --height 150 --spp 4)
"$render" "${picture[@]}" --out full.exr >/dev/null 2>err.txt || fail "full render: $(cat err.txt)"
regions=("0,0,101,75" "101,0,102,75" "0,75,101,75" "101,75,102,75")
for n in 0 1 2 3; do
  "$render" "${picture[@]}" --region "${regions[$n]}" --out "region-$n.exr" >/dev/null 2>err.txt || fail "region ${regions[$n]}: $(cat err.txt)"
done
info=$("$iinfo" -v region-3.exr)
if echo "$info" | grep -q "pixel data origin: x=101, y=75" && echo "$info" | grep -q "full/display size: 203 x 150" &&
   echo "$info" | grep -q "region-3.exr : *102 x *75"; then
  pass "a region's EXR has the region as data window inside the full display window"
else
  fail "region-3.exr windows: $info"
fi
# Disjoint data windows added: each pixel is its region's value plus zeros, exactly.
"$oiiotool" region-0.exr region-1.exr --add region-2.exr --add region-3.exr --add -o merged.exr 2>err.txt || fail "oiiotool: $(cat err.txt)"
if same_image merged.exr full.exr; then pass "four regions merged equal the full render bit for bit"
else fail "the merged regions differ from the full render: $("$IDIFF" merged.exr full.exr | tail -2)"; fi

# --- Flags take effect in command-line order: --preset replaces what came before it. -----------
"$render" --width 64 --height 48 --preset realtime --out order-preset.png >/dev/null 2>&1
"$render" --width 64 --height 48 --spp 16 --fresnel exact --preset realtime --out order-before.png >/dev/null 2>&1
"$render" --width 64 --height 48 --preset realtime --spp 16 --out order-after.png >/dev/null 2>&1
if ! same_image order-before.png order-preset.png; then fail "flags before --preset were not replaced by it"
elif same_image order-after.png order-preset.png; then fail "a flag after --preset did not adjust it"
else pass "--preset replaces the flags before it; flags after it adjust it"; fi

# --- Progress: a line on a terminal (script(1) gives one), nothing otherwise or with --quiet. ---
# Long enough for the first line (due after half a second) on a fast CPU: ~1.5 s with 16 lanes.
slow=(--preset reference --width 1600 --height 1200 --scene lab-demo)
"$render" "${slow[@]}" --out piped.exr >/dev/null 2>piped-err.txt || fail "render with stderr to a file"
if [ -s piped-err.txt ]; then fail "progress written to a non-terminal: $(cat piped-err.txt)"
else pass "no progress when stderr is not a terminal"; fi
if command -v script >/dev/null; then
  script -qec "$render ${slow[*]} --out tty.exr" /dev/null > tty.txt 2>&1
  if grep -aq "%  [0-9.]* Mrays/s (primary)  [0-9]* s left" tty.txt; then pass "a progress line on a terminal"
  else fail "no progress line on a terminal: $(tr '\r' '\n' < tty.txt | tail -3)"; fi
  script -qec "$render ${slow[*]} --quiet --out quiet.exr" /dev/null > quiet.txt 2>&1
  if grep -aq "Mrays/s" quiet.txt; then fail "progress shown despite --quiet"; else pass "--quiet shows no progress"; fi
else
  echo "SKIPPED (progress on a terminal): script(1) is missing"
fi

finish
