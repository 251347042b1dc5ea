#!/usr/bin/env bash
# run-installed.sh PREFIX SOURCE_DIR BUILD_DIR XVFB_STATE
# The installed programs on their own (docs/install.md): PREFIX holds what `cmake --install`
# put there, outside both trees. First no source or build path may be in the installed
# binaries (strings). Then, in a private mount namespace where SOURCE_DIR and BUILD_DIR are
# empty folders (bind mounts over them), $TUFT_DATA_DIR unset and the working folder a fresh
# one, the installed tuft runs info, export, render and bake on installed samples and the
# installed tuft-modeler opens one under the test Xvfb. What they write is compared with what
# the build tree's tuft writes from the same samples (info, export, bake byte for byte), the
# picture with the screenshot test's baseline.
set -euo pipefail
prefix=${1:?usage: run-installed.sh PREFIX SOURCE_DIR BUILD_DIR XVFB_STATE}
source_dir=$(cd "$2" && pwd -P)
build_dir=$(cd "$3" && pwd -P)
xvfb_state=$4
fail() { echo "run-installed.sh: FAIL: $*" >&2; exit 1; }

tuft="$prefix/bin/tuft"
modeler="$prefix/bin/tuft-modeler"
samples="$prefix/share/tuft/samples"
[[ -x "$tuft" && -x "$modeler" ]] || fail "no installed programs in $prefix/bin"
[[ -f "$samples/anime-bob.tuft.json" && -f "$prefix/share/tuft/heads/mannequin.ply" ]] ||
  fail "no installed data in $prefix/share/tuft"
case "$(cd "$prefix" && pwd -P)/" in
  "$source_dir"/* | "$build_dir"/*) fail "the prefix $prefix is inside a tree it must do without" ;;
esac

for binary in "$tuft" "$modeler"; do
  if found=$(strings -a "$binary" | grep -F -e "$source_dir" -e "$build_dir"); then
    fail "$binary names a source or build path: $(head -n 3 <<<"$found")"
  fi
done
echo "no source or build path in the installed binaries"

work=$(mktemp -d "${TMPDIR:-/tmp}/tuft-installed.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir "$work/empty" "$work/run" "$work/expected" "$work/home"

# What the build tree's tuft makes of the same samples, to compare with.
built="$build_dir/app/cli/tuft"
(
  unset TUFT_DATA_DIR
  "$built" info "$samples/fig11g.tuft.json" >"$work/expected/info.txt"
  "$built" export "$samples/fig9.tuft.json" -o "$work/expected/fig9.vtp" >/dev/null
  "$built" bake "$samples/fig11g.tuft.json" -o "$work/expected/baked.tuft.json"
  "$built" info "$samples/fig9.tuft.json" --json >"$work/expected/fig9-info.json"
)
cp "$source_dir/tests/baselines/anime-bob-three-quarter.png" "$work/expected/"
fig9_tufts=$(grep -oE '"totalTufts": *[0-9]+' "$work/expected/fig9-info.json" | grep -oE '[0-9]+$' | head -n 1)
[[ -n "$fig9_tufts" ]] || fail "no tuft count in $(cat "$work/expected/fig9-info.json")"

display=""
if [[ -f "$xvfb_state/display" ]]; then display=$(cat "$xvfb_state/display"); fi
[[ -n "$display" ]] || display=${DISPLAY:-}
[[ -n "$display" ]] || fail "no X display (the xvfb fixture did not start)"

cat >"$work/inside.sh" <<'INSIDE'
set -euo pipefail
source_dir=$1 build_dir=$2 empty=$3 prefix=$4 work=$5 fig9_tufts=$6
fail() { echo "run-installed.sh: FAIL: $*" >&2; exit 1; }
mount --bind "$empty" "$source_dir"
case "$build_dir/" in "$source_dir"/*) ;; *) mount --bind "$empty" "$build_dir" ;; esac
[[ -z "$(ls -A "$source_dir")" && -z "$(ls -A "$build_dir")" ]] || fail "the trees are still visible"
echo "source and build trees hidden: $source_dir $build_dir"
unset TUFT_DATA_DIR
export HOME="$work/home" XDG_DATA_HOME="$work/home/.local/share" XDG_CONFIG_HOME="$work/home/.config"
cd "$work/run"
tuft="$prefix/bin/tuft" samples="$prefix/share/tuft/samples"

"$tuft" --version | tee version.txt
grep -qE '^tuft [0-9]+\.[0-9]+\.[0-9]+$' version.txt || fail "tuft --version: $(cat version.txt)"
"$tuft" info "$samples/fig11g.tuft.json" >info.txt
cmp info.txt "$work/expected/info.txt" || fail "tuft info differs: $(cat info.txt)"
echo "tuft info: $(head -n 1 info.txt)"
"$tuft" export "$samples/fig9.tuft.json" -o fig9.vtp >/dev/null
cmp fig9.vtp "$work/expected/fig9.vtp" || fail "tuft export: fig9.vtp differs"
echo "tuft export: fig9.vtp, $(stat -c %s fig9.vtp) bytes, as the build tree's"
"$tuft" bake "$samples/fig11g.tuft.json" -o baked.tuft.json
cmp baked.tuft.json "$work/expected/baked.tuft.json" || fail "tuft bake differs"
echo "tuft bake: baked.tuft.json as the build tree's"
"$tuft" render "$samples/anime-bob.tuft.json" -o bob.png --view three-quarter --size 400x400 \
  --baseline "$work/expected/anime-bob-three-quarter.png"
echo "tuft render: bob.png matches the anime-bob-three-quarter baseline"

# The modeler opens the file on its command line (not its default sample): the first rebuild
# sweeps fig9's tufts.
"$prefix/bin/tuft-modeler" --quit-after-first-frame --no-recovery --timing \
  "$samples/fig9.tuft.json" 2>modeler.txt || { cat modeler.txt >&2; fail "tuft-modeler failed"; }
grep -qE "rebuild: .*\(${fig9_tufts} swept" modeler.txt ||
  { cat modeler.txt >&2; fail "tuft-modeler did not open fig9 ($fig9_tufts tufts)"; }
grep -q "first frame after" modeler.txt || { cat modeler.txt >&2; fail "tuft-modeler drew no frame"; }
echo "tuft-modeler: opened fig9.tuft.json ($fig9_tufts tufts) and drew its first frame"
INSIDE

DISPLAY="$display" unshare --mount --propagation private \
  bash "$work/inside.sh" "$source_dir" "$build_dir" "$work/empty" "$prefix" "$work" "$fig9_tufts"
echo "run-installed.sh: all installed programs passed"
