#!/usr/bin/env bash
# The benchmarks that need an X display, on a private Xvfb (tests/xvfb/start.sh; without Xvfb
# installed, on the $DISPLAY there is): the frame times (tuft_bench_render) and, when the
# modeler is given, its start-up time to the first frame (modeler_timing.py). Usage:
#   run_display_benchmarks.sh OUT_DIR REPETITIONS TUFT_BENCH_RENDER [TUFT_MODELER]
# Writes OUT_DIR/render.json (Google Benchmark's JSON) and OUT_DIR/modeler.json.
set -euo pipefail
out=${1:?usage: run_display_benchmarks.sh OUT_DIR REPETITIONS TUFT_BENCH_RENDER [TUFT_MODELER]}
repetitions=${2:?repetitions}
render=${3:?tuft_bench_render}
modeler=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
xvfb="$here/../xvfb"
state="$out/xvfb"
mkdir -p "$out"
"$xvfb/start.sh" "$state"
trap '"$xvfb/stop.sh" "$state" >/dev/null 2>&1 || true' EXIT

"$xvfb/with-display.sh" "$state" "$render" --benchmark_repetitions="$repetitions" \
  --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/render.json" --benchmark_out_format=json

if [[ -n "$modeler" ]]; then
  project="$out/full-head-fill.tuft.json"
  "$render" --write-project="$project"
  "$xvfb/with-display.sh" "$state" python3 "$here/modeler_timing.py" "$modeler" \
    "$out/modeler.json" "$repetitions" "bundled sample (no argument)=" "full-head fill=$project"
fi
