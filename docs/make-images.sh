#!/usr/bin/env bash
# Remakes the pictures in README.md and docs/ from the bundled samples with the project's own
# CLI and modeler. Usage: docs/make-images.sh [BUILD_DIR]   (default build/default; run `make`
# first). Needs xvfb-run, ImageMagick's convert and python3.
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
# The modeler's power tools (docs/modeler.md): its own window, saved by tuft-modeler
# --screenshot under Xvfb (always: the pictures are of a 1280 x 800 window on a bare X server),
# of projects made here from the bundled anime-bob sample.
modeler=$build/app/modeler/tuft-modeler
# A fixed folder, since the status bar names the project's path in the pictures.
work=/tmp/tuft-images
rm -rf "$work" && mkdir -p "$work"
shot() { # PROJECT NAME OPTIONS...: docs/images/NAME.png; tried again when it comes out black
  # (or not at all: a window that waits on a question is given up after two minutes)
  for try in 1 2 3; do
    rm -f "$out/$2.png"
    timeout 120 xvfb-run -a -s "-screen 0 1280x1024x24" "$modeler" "$1" --no-recovery \
      --screenshot "$out/$2.png" "${@:3}" || true
    [[ -f "$out/$2.png" && $(convert "$out/$2.png" -format '%[fx:mean>0.05]' info:) == 1 ]] && return 0
    echo "make-images.sh: no picture of the window for $2.png (try $try)" >&2
  done
  return 1
}
# derive OUT PYTHON: the anime-bob sample as `p`, changed by PYTHON, written to $work/OUT.
derive() {
  python3 - "$root/data/samples/anime-bob.tuft.json" "$work/$1" "$2" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(p, open(sys.argv[2], "w"), indent=1)
PY
}
bob=$root/data/samples/anime-bob.tuft.json
# Many tufts at once: sixteen tufts of the back and the crown selected from behind, as a
# Ctrl+drag box over them selects them; their outlines, the Transform panel for all of them.
shot "$bob" modeler-selection --view back \
  --select 14,15,16,17,18,19,23,24,25,26,27,31,32,33,36,37
# Groups: the fringe in a hidden group (not drawn in the front view), the left side locked.
derive anime-bob-grouped.tuft.json 'p["name"] = "Anime bob, grouped"
p["groups"] = [{"id": 1, "name": "Fringe", "tufts": list(range(1, 8)), "hidden": True},
               {"id": 2, "name": "Left side", "tufts": [8, 9, 10], "locked": True},
               {"id": 3, "name": "Right side", "tufts": [11, 12, 13]}]'
shot "$work/anime-bob-grouped.tuft.json" modeler-groups --view front
# Symmetry: every left tuft linked to its right twin (mirrorOf, both ways), Symmetry on, the
# twins "left side 1" and "right side 1" selected.
derive anime-bob-twins.tuft.json 'p["name"] = "Anime bob, twins"
pairs = [(2, 3), (4, 5), (6, 7), (8, 11), (9, 12), (10, 13), (14, 22), (15, 21), (16, 20),
         (17, 19), (23, 30), (24, 29), (25, 28), (26, 27), (31, 35), (32, 34), (37, 39)]
tufts = {t["id"]: t for t in p["tufts"]}
for a, b in pairs:
    tufts[a]["mirrorOf"] = b
    tufts[b]["mirrorOf"] = a'
shot "$work/anime-bob-twins.tuft.json" modeler-symmetry --symmetry --select 8,11 --view front
# Reference images: the whole bob rendered from the front with toon shading (tuft render) as
# the front reference of a project that has only the fringe and the crown, the picture sized
# and moved so that its head lies on the modeler's (the render frames the hair and the head:
# 41.6 cm high, its centre 4.2 cm below H).
"${run[@]}" "$tuft" render "$bob" -o "$work/sheet-front.png" --size 600x600 --view front \
  --style toon
derive anime-bob-references.tuft.json 'p["name"] = "Anime bob, fringe over a front sheet"
p["tufts"] = [t for t in p["tufts"] if t["name"].startswith(("fringe", "crown"))]
p["references"] = [{"view": "front", "image": "sheet-front.png", "opacity": 0.5,
                    "height": 41.6, "offset": [0, -4.2]}]'
shot "$work/anime-bob-references.tuft.json" modeler-references --view front
rm -r "$work"
