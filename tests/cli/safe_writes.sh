#!/usr/bin/env bash
# whitted-render's output is complete or absent: a full disk, a signal, two renderers writing
# the same file, a symbolic link and a user's file with the old temporary name each leave
# either the previous file or a complete new image, no temporary file, and an honest exit status;
# the temporary a SIGKILL leaves is removed by the next render of that file.
# Usage: safe_writes.sh WHITTED_RENDER IDIFF WORK_DIR
set -uo pipefail
render=$1
IDIFF=$2
source "$(dirname "$0")/../lib/checks.sh"
work=$3

rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
small=(--preset realtime --width 320 --height 240)

# No temporary file anywhere under the directory: ".NAME.whitted-HOST-PID.XXXXXX" (or the old
# NAME.partial).
no_temporaries() {
  local left
  left=$(find "$1" -name '.*.??????' -o -name '*.partial' -newer "$work/started" | grep -v '/mine\.png\.partial$' || true)
  if [ -n "$left" ]; then fail "$2: temporary files left: $left"; else pass "$2: no temporary file"; fi
}
touch "$work/started"

"$render" "${small[@]}" --scene lab-demo --out ref-a.png >/dev/null || fail "reference render a"
"$render" "${small[@]}" --scene csg --out ref-b.png >/dev/null || fail "reference render b"

# --- A full disk (a 1 MiB tmpfs with 4 KiB free): exit 1, "No space left", no file. ------------
mkdir -p full
if mount -t tmpfs -o size=1m tmpfs full 2>mount.err; then
  dd if=/dev/zero of=full/filler bs=1k count=1020 status=none 2>/dev/null || true
  for ext in png bmp gif webp jpg exr tif; do
    "$render" "${small[@]}" --out "full/x.$ext" >out.txt 2>err.txt
    status=$?
    if [ $status -ne 1 ]; then fail "full disk .$ext: exit $status (expected 1): $(cat out.txt err.txt)"
    elif ! grep -q "No space left on device" err.txt; then fail "full disk .$ext: stderr does not say why: $(cat err.txt)"
    elif [ -e "full/x.$ext" ]; then fail "full disk .$ext: x.$ext exists"
    else pass "full disk .$ext: exit 1, '$(cat err.txt)'"; fi
  done
  no_temporaries full "full disk"
  umount full
else
  echo "SKIPPED (full disk): cannot mount a tmpfs here: $(cat mount.err)"
fi

# --- A signal while rendering: exit 128 + N, no output, no temporary. ---------------------------
# The render would take a minute or more on any CPU, so that the signal always finds it rendering.
for signal in TERM INT HUP; do
  "$render" --preset reference --spp 1024 --width 1280 --height 960 --out "killed-$signal.exr" >/dev/null 2>err.txt &
  pid=$!
  sleep 1.5
  kill -s "$signal" $pid
  wait $pid
  status=$?
  expected=$((128 + $(kill -l "$signal")))
  if [ $status -ne $expected ]; then fail "SIG$signal: exit $status (expected $expected): $(cat err.txt)"
  elif [ -e "killed-$signal.exr" ]; then fail "SIG$signal: the output exists"
  elif ! grep -q "was not written" err.txt; then fail "SIG$signal: stderr does not say so: $(cat err.txt)"
  else pass "SIG$signal: exit $status, '$(cat err.txt)'"; fi
done
# While the image is encoded and written (a 3840x2160 EXR renders in about 0.5 s at the
# realtime preset and takes seconds to encode and write): the same outcome.
echo "an older picture" > big.exr
"$render" --preset realtime --width 3840 --height 2160 --out big.exr >/dev/null 2>err.txt &
pid=$!
sleep 1.5
kill -s TERM $pid
wait $pid
status=$?
if [ $status -eq 0 ]; then
  # The write won the race: then the file must be the whole new image.
  if "$IDIFF" -q big.exr big.exr >/dev/null 2>&1 && [ "$(head -c 16 big.exr)" != "an older picture" ]; then
    pass "SIGTERM after the write: exit 0 and a complete new image"
  else fail "SIGTERM after the write: exit 0 but big.exr is not a readable new image"; fi
elif [ $status -ne 143 ]; then fail "SIGTERM while writing: exit $status (expected 143): $(cat err.txt)"
elif [ "$(cat big.exr)" != "an older picture" ]; then fail "SIGTERM while writing: the previous file was changed"
else pass "SIGTERM while writing: exit 143, the previous file intact, '$(cat err.txt)'"; fi
# GIF is encoded by OpenImageIO in one call that no flag reaches (2048x1536 takes 8 s on a 2-core
# EPYC): the program's watchdog answers for it, removing the temporary and ending the process
# within a quarter of a second of the signal. The test allows 4 s, half of the encoding.
echo "an older picture" > big.gif
"$render" --preset realtime --width 2048 --height 1536 --out big.gif >/dev/null 2>err.txt &
pid=$!
sleep 3
kill -s TERM $pid
for _ in $(seq 40); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
if kill -0 $pid 2>/dev/null; then
  fail "SIGTERM while encoding a GIF: still running 4 s later"
  kill -s KILL $pid
fi
wait $pid
status=$?
if [ $status -ne 143 ]; then fail "SIGTERM while encoding a GIF: exit $status (expected 143): $(cat err.txt)"
elif [ "$(cat big.gif)" != "an older picture" ]; then fail "SIGTERM while encoding a GIF: the previous file was changed"
else pass "SIGTERM while encoding a GIF: exit 143, the previous file intact, '$(cat err.txt)'"; fi
no_temporaries . "SIGTERM while encoding a GIF"
# SIGKILL cannot be answered: its temporary stays, named for its process, and the next render of
# the same file removes it (the process is gone) while writing its own.
"$render" --preset reference --spp 1024 --width 1280 --height 960 --out killed-KILL.exr >/dev/null 2>&1 &
pid=$!
sleep 1.5
kill -s KILL $pid
wait $pid 2>/dev/null
left=$(find . -maxdepth 1 -name ".killed-KILL.exr.whitted-*-$pid.??????")
if [ -z "$left" ]; then fail "SIGKILL: no temporary named for process $pid: $(ls -a)"
elif ! "$render" "${small[@]}" --out killed-KILL.exr >/dev/null 2>err.txt; then fail "the render after SIGKILL: $(cat err.txt)"
elif [ -e "$left" ]; then fail "the render after SIGKILL left the dead process's $left"
elif [ ! -s killed-KILL.exr ]; then fail "the render after SIGKILL wrote no image"
else pass "SIGKILL left $left; the next render of that file removed it and wrote its image"; fi
no_temporaries . "signals"

# --- A time limit cuts a render: the image is written, black where no tile was begun, and the
# cut is said on stderr, in the result line and in the image's whitted:limits. ------------------
"$render" --preset reference --spp 1024 --width 1280 --height 960 --time-limit 0.5 --out limited.exr >out.txt 2>err.txt
status=$?
limits=$(iinfo -v limited.exr 2>/dev/null | grep 'whitted:limits' || true)
if [ $status -ne 0 ]; then fail "--time-limit: exit $status: $(cat err.txt)"
elif ! grep -q "the time limit (0.5 s) cut the render: .* of the pixels rendered, the rest black" err.txt; then fail "--time-limit: stderr does not say so: $(cat err.txt)"
elif ! grep -q "cut by the time limit" out.txt; then fail "--time-limit: the result line does not say so: $(cat out.txt)"
elif [[ "$limits" != *"time limit (0.5 s) cut the render"* ]]; then fail "--time-limit: whitted:limits is '$limits'"
else pass "--time-limit 0.5: exit 0, '$(cat err.txt)', recorded in the image"; fi

# --- Two renderers, one --out: both succeed, the file is one whole image of the two. ------------
for trial in 1 2 3 4; do
  "$render" "${small[@]}" --scene lab-demo --out shared.png >/dev/null 2>err-a.txt &
  a=$!
  "$render" "${small[@]}" --scene csg --out shared.png >/dev/null 2>err-b.txt &
  b=$!
  wait $a; status_a=$?
  wait $b; status_b=$?
  if [ $status_a -ne 0 ] || [ $status_b -ne 0 ]; then
    fail "concurrent trial $trial: exits $status_a and $status_b: $(cat err-a.txt err-b.txt)"
  elif same_image shared.png ref-a.png || same_image shared.png ref-b.png; then
    pass "concurrent trial $trial: both exit 0, the file is one complete image"
  else
    fail "concurrent trial $trial: shared.png is neither render"
  fi
done
no_temporaries . "concurrent writers"

# --- Through symbolic links: the link stays a link, its target gets the image. -------------------
mkdir -p target links
echo old > target/real.png
chmod 640 target/real.png
ln -sf ../target/real.png links/relative.png
ln -sf "$work/target/absolute.png" links/absolute.png   # dangling until written
for link in relative absolute; do
  if ! "$render" "${small[@]}" --scene lab-demo --out "links/$link.png" >/dev/null 2>err.txt; then
    fail "symlink $link: $(cat err.txt)"
  elif [ ! -L "links/$link.png" ]; then fail "symlink $link: the link was replaced by a file"
  elif ! same_image "links/$link.png" ref-a.png; then fail "symlink $link: the target is not the image"
  else pass "symlink $link: still a link, its target written"; fi
done
mode=$(stat -c %a target/real.png)
if [ "$mode" = 640 ]; then pass "the replaced file keeps its mode (640)"; else fail "mode of the replaced file: $mode, was 640"; fi
no_temporaries . "symbolic links"

# --- A user's file named like the old fixed temporary is not touched. ----------------------------
echo "the user's own data" > mine.png.partial
"$render" "${small[@]}" --out mine.png >/dev/null 2>err.txt || fail "render beside a .partial file: $(cat err.txt)"
if [ "$(cat mine.png.partial)" = "the user's own data" ]; then pass "mine.png.partial untouched"
else fail "mine.png.partial was clobbered"; fi

finish
