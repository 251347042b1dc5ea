#!/usr/bin/env bash
# check-deb.sh BUILD_DIR WORK SOURCE_DIR VERSION
# The .deb of `make package`: made by cpack from the binaries already built, checked by
# lintian (no error; the warnings left are explained in docs/install.md), its contents listed
# and checked, unpacked with dpkg -x into a throw-away root (never into this machine's
# system), and the unpacked programs run from there.
set -euo pipefail
build=${1:?usage: check-deb.sh BUILD_DIR WORK SOURCE_DIR VERSION}
work=$2 source_dir=$3 version=$4
fail() { echo "check-deb.sh: FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT

cpack --config "$build/CPackConfig.cmake" -B "$work/package" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack"; }
deb="$work/package/tuft_${version}_amd64.deb"
[[ -f "$deb" ]] || { cat "$work/cpack.log" >&2; fail "no $deb"; }
echo "built $(basename "$deb"): $(stat -c %s "$deb") bytes"

echo "Depends: $(dpkg-deb -f "$deb" Depends)"
for dependency in libvtk9.1 libqt5widgets5 libassimp5 libc6; do
  dpkg-deb -f "$deb" Depends | grep -q "$dependency" || fail "dpkg-shlibdeps found no $dependency"
done

dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' >"$work/contents.txt"
for path in \
    /usr/bin/tuft /usr/bin/tuft-modeler \
    /usr/share/tuft/heads/mannequin.ply /usr/share/tuft/heads/mannequin.json \
    /usr/share/tuft/samples/anime-bob.tuft.json /usr/share/tuft/samples/fig9.tuft.json \
    /usr/share/applications/io.github.tuft.modeler.desktop \
    /usr/share/metainfo/io.github.tuft.modeler.metainfo.xml \
    /usr/share/mime/packages/tuft.xml \
    /usr/share/icons/hicolor/scalable/apps/io.github.tuft.modeler.svg \
    /usr/share/icons/hicolor/48x48/apps/io.github.tuft.modeler.png \
    /usr/share/icons/hicolor/256x256/apps/io.github.tuft.modeler.png \
    /usr/share/man/man1/tuft.1.gz /usr/share/man/man1/tuft-modeler.1.gz \
    /usr/share/doc/tuft/copyright /usr/share/doc/tuft/changelog.gz \
    /usr/share/doc/tuft/README.md /usr/share/doc/tuft/docs/install.md \
    /usr/include/tuft/sweep.h /usr/include/tuft/vtk/writers.h \
    /usr/lib/libtuft_core.a /usr/lib/libtuft_vtk.a \
    /usr/lib/cmake/tuft/tuftConfig.cmake /usr/lib/cmake/tuft/tuftConfigVersion.cmake \
    /usr/lib/cmake/tuft/tuftCoreTargets.cmake /usr/lib/cmake/tuft/tuftVtkTargets.cmake; do
  grep -qx "$path" "$work/contents.txt" || fail "$path is not in the package"
done
if grep -E '^/usr/local|/build/|tuft-make-' "$work/contents.txt"; then
  fail "the package holds files it should not"
fi
echo "contents: $(grep -vc '/$' "$work/contents.txt") files, the expected ones among them"

lintian --fail-on error --tag-display-limit 0 "$deb" >"$work/lintian.txt" 2>&1 ||
  { cat "$work/lintian.txt" >&2; fail "lintian found errors"; }
echo "lintian: no errors; $(grep -c '^W:' "$work/lintian.txt" || true) warnings:"
grep -E '^[EW]:' "$work/lintian.txt" | sed 's/^/  /' || true

root="$work/root"
dpkg -x "$deb" "$root"
version_line=$(env -u TUFT_DATA_DIR "$root/usr/bin/tuft" --version)
[[ "$version_line" == "tuft $version" ]] || fail "tuft --version printed: $version_line"
echo "unpacked tuft --version: $version_line"
(cd "$work" && env -u TUFT_DATA_DIR "$root/usr/bin/tuft" info "$root/usr/share/tuft/samples/fig9.tuft.json" >info.txt) ||
  fail "the unpacked tuft cannot read its sample"
echo "unpacked tuft info: $(head -n 1 "$work/info.txt")"
QT_QPA_PLATFORM=offscreen "$root/usr/bin/tuft-modeler" --version | grep -qx "tuft-modeler $version" ||
  fail "tuft-modeler --version"
echo "unpacked tuft-modeler --version: tuft-modeler $version"
