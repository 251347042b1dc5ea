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
render() {
  "${run[@]}" "$tuft" render "$root/data/samples/$1.tuft.json" -o "$out/$2.png" --size 480x480 \
    --view "$3" "${@:4}"
}
render anime-bob anime-bob-three-quarter three-quarter
render anime-bob anime-bob-back back
render anime-fill anime-fill-three-quarter three-quarter
render anime-bob anime-bob-toon three-quarter --style toon
render styles-hairstyle styles-hairstyle three-quarter
render styles-shapes styles-shapes back
render styles-twists styles-twists back
render styles-curls styles-curls right
render fig9 fig9-back back
render fig10-base fig10-base back
for v in a b c d e f g h; do render fig11$v fig11$v back; done
# The Fig. 11 overview in the README: the eight variants in two rows (ImageMagick).
i=$out
convert $i/fig11a.png $i/fig11b.png $i/fig11c.png $i/fig11d.png +append /tmp/fig11-row1.png
convert $i/fig11e.png $i/fig11f.png $i/fig11g.png $i/fig11h.png +append /tmp/fig11-row2.png
convert /tmp/fig11-row1.png /tmp/fig11-row2.png -append -resize 50% $i/fig11-all.png
# The rigged bob swinging (docs/rig.md): five moments of its second rock side by side, the
# hair posed by the spring-bone simulation (tuft render --swing-time).
strip=$(mktemp -d)
for t in 1.20 1.45 1.70 1.95 2.20; do
  "${run[@]}" "$tuft" render "$root/data/samples/anime-bob-rig.tuft.json" -o "$strip/$t.png" \
    --size 320x320 --view front --swing-time "$t"
done
convert "$strip"/1.20.png "$strip"/1.45.png "$strip"/1.70.png "$strip"/1.95.png \
  "$strip"/2.20.png +append "$out/swing-strip.png"
rm -r "$strip"
# docs/images/modeler.png is the modeler's own window:
#   xvfb-run -a -s "-screen 0 1280x1024x24" build/default/app/modeler/tuft-modeler \
#     data/samples/anime-fill.tuft.json --toon --select 1 --screenshot docs/images/modeler.png
