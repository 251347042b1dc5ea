#!/usr/bin/env bash
# Remakes the pictures in README.md and docs/ from the bundled samples with the project's own
# CLI. Usage: docs/make-images.sh [BUILD_DIR]   (default build/default; run `make` first)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/default}
tuft=$build/app/cli/tuft
out=$root/docs/images
mkdir -p "$out"
run=()
[[ -n "${DISPLAY:-}" ]] || run=(xvfb-run -a -s "-screen 0 1280x1024x24")
render() { "${run[@]}" "$tuft" render "$root/data/samples/$1.tuft.json" -o "$out/$2.png" --size 480x480 --view "$3"; }
render anime-bob anime-bob-three-quarter three-quarter
render anime-bob anime-bob-back back
render anime-fill anime-fill-three-quarter three-quarter
render fig9 fig9-back back
render fig10-base fig10-base back
for v in a b c d e f g h; do render fig11$v fig11$v back; done
