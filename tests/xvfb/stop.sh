#!/usr/bin/env bash
# Stops the private Xvfb that start.sh started (the ctest fixture "xvfb"). Usage:
#   stop.sh STATE_DIR
# Only a process that is still an Xvfb is signalled (the pid may have been reused).
set -euo pipefail
state=${1:?usage: stop.sh STATE_DIR}
if [[ -f "$state/pid" ]]; then
  pid=$(cat "$state/pid")
  if [[ "$pid" =~ ^[0-9]+$ ]] && [[ "$(cat "/proc/$pid/comm" 2>/dev/null || true)" == Xvfb ]]; then
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then kill -9 "$pid" 2>/dev/null || true; fi
    echo "stop.sh: stopped Xvfb (pid $pid)"
  fi
fi
rm -f "$state/pid" "$state/display" "$state/displayfd"
