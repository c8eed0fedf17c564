# Sourced by the Xvfb tests inside their X session (tests/viewer/*.sh).

# Waits (up to 30 s, the machine may be busy) until viewer.log has at least $2 lines matching $1.
wait_for() {
  for _ in $(seq 300); do
    [ "$(grep -c "$1" viewer.log 2>/dev/null || true)" -ge "$2" ] && return 0
    sleep 0.1
  done
  echo "timed out waiting for \"$1\""; cat viewer.log; return 1
}

# Waits (up to 10 s) for a window whose name matches $1 and prints its id.
find_window() {
  local wid=""
  for _ in $(seq 100); do
    wid=$(xdotool search --name "$1" 2>/dev/null | head -n 1 || true)
    [ -n "$wid" ] && { echo "$wid"; return 0; }
    sleep 0.1
  done
  return 1
}
