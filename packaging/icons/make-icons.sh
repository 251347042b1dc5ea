#!/usr/bin/env bash
# Remakes the modeler's icon: the SVG with tuft-make-icon (app/tools/make_icon.cpp), the PNG
# sizes of the hicolor theme from it with rsvg-convert. Usage, at the repository root:
#   packaging/icons/make-icons.sh build/default/app/tools/tuft-make-icon
set -euo pipefail
tool=${1:?usage: make-icons.sh PATH/TO/tuft-make-icon}
here=$(cd "$(dirname "$0")" && pwd)
id=io.github.tuft.modeler
"$tool" "$here/$id.svg"
for size in 16 32 48 64 128 256; do
  mkdir -p "$here/$size"
  rsvg-convert --width "$size" --height "$size" "$here/$id.svg" --output "$here/$size/$id.png"
done
