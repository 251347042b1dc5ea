#!/usr/bin/env bash
# check-desktop.sh PREFIX: the installed desktop integration as its readers see it: the menu
# entry (desktop-file-validate), the AppStream file (appstreamcli validate --no-net), the MIME
# type (update-mime-database on a copy: *.tuft.json is ours, and opens in the modeler), the
# icons (the sizes their folders say).
set -euo pipefail
prefix=${1:?usage: check-desktop.sh PREFIX}
fail() { echo "check-desktop.sh: FAIL: $*" >&2; exit 1; }
id=io.github.tuft.modeler
share="$prefix/share"

desktop-file-validate "$share/applications/$id.desktop" || fail "desktop-file-validate"
grep -qx 'Exec=tuft-modeler %f' "$share/applications/$id.desktop" || fail "Exec is not tuft-modeler %f"
grep -qx 'MimeType=application/x-tuft-project+json;' "$share/applications/$id.desktop" ||
  fail "the menu entry does not open application/x-tuft-project+json"
echo "desktop-file-validate: $id.desktop valid"

appstreamcli validate --no-net --pedantic "$share/metainfo/$id.metainfo.xml" ||
  fail "appstreamcli validate"

work=$(mktemp -d "${TMPDIR:-/tmp}/tuft-mime.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/mime/packages"
cp "$share/mime/packages/tuft.xml" "$work/mime/packages/"
update-mime-database "$work/mime"
grep -qx '60:application/x-tuft-project+json:\*.tuft.json' "$work/mime/globs2" ||
  fail "no *.tuft.json glob in globs2: $(cat "$work/mime/globs2")"
grep -q 'application/x-tuft-project+json application/json' "$work/mime/subclasses" ||
  fail "the type is not a subclass of application/json"
echo "shared-mime-info: *.tuft.json is application/x-tuft-project+json"

for size in 16 32 48 64 128 256; do
  png="$share/icons/hicolor/${size}x${size}/apps/$id.png"
  file -b "$png" | grep -q "PNG image data, $size x $size," || fail "$png: $(file -b "$png")"
done
grep -q '<svg' "$share/icons/hicolor/scalable/apps/$id.svg" || fail "no scalable icon"
echo "icons: scalable and 16..256 px"
