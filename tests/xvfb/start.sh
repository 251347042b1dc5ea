#!/usr/bin/env bash
# Starts a private Xvfb for the tests that render (the ctest fixture "xvfb"). Usage:
#   start.sh STATE_DIR
# The server picks a free display itself (-displayfd) and reports it once it accepts
# connections; the display (":N") and the server's pid are written to STATE_DIR/display and
# STATE_DIR/pid for with-display.sh and stop.sh. Without Xvfb installed, the tests fall back to
# the $DISPLAY they run under (a desktop, or xvfb-run).
set -euo pipefail
state=${1:?usage: start.sh STATE_DIR}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$state"
# A server left behind by an interrupted run.
"$here/stop.sh" "$state" >/dev/null 2>&1 || true

if ! command -v Xvfb >/dev/null 2>&1; then
  if [[ -n "${DISPLAY:-}" ]]; then
    echo "start.sh: Xvfb is not installed; the rendering tests use DISPLAY=$DISPLAY"
    exit 0
  fi
  echo "start.sh: Xvfb is not installed and DISPLAY is not set; install xvfb (./setup.sh does)" >&2
  exit 1
fi

: >"$state/displayfd"
# setsid: the server must outlive this script and must not hold ctest's output pipes open.
# -noreset: otherwise the server resets (and refuses connections) each time its last client
# leaves, which is after every test.
setsid Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset \
  3>"$state/displayfd" </dev/null >"$state/xvfb.log" 2>&1 &
pid=$!
echo "$pid" >"$state/pid"

for _ in $(seq 1 300); do
  if grep -qE '^[0-9]+$' "$state/displayfd" 2>/dev/null; then
    number=$(head -n 1 "$state/displayfd")
    if [[ -S /tmp/.X11-unix/X$number ]] || [[ -e /tmp/.X$number-lock ]]; then
      echo ":$number" >"$state/display"
      echo "start.sh: Xvfb (pid $pid) is serving :$number"
      exit 0
    fi
  fi
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "start.sh: Xvfb exited before accepting connections; its log:" >&2
    cat "$state/xvfb.log" >&2 || true
    rm -f "$state/pid"
    exit 1
  fi
  sleep 0.1
done
echo "start.sh: Xvfb (pid $pid) did not report a display within 30 s; its log:" >&2
cat "$state/xvfb.log" >&2 || true
"$here/stop.sh" "$state" || true
exit 1
