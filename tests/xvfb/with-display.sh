#!/usr/bin/env bash
# Runs a command on the private Xvfb of the ctest fixture "xvfb". Usage:
#   with-display.sh STATE_DIR COMMAND [ARG...]
# DISPLAY comes from STATE_DIR/display while that server runs; otherwise the existing
# $DISPLAY (a desktop, xvfb-run) is kept as it is.
set -euo pipefail
state=${1:?usage: with-display.sh STATE_DIR COMMAND [ARG...]}
shift
if [[ -f "$state/display" && -f "$state/pid" ]] && kill -0 "$(cat "$state/pid")" 2>/dev/null; then
  DISPLAY=$(cat "$state/display")
  export DISPLAY
fi
exec "$@"
