#!/usr/bin/env bash
# Makes the Python environment of the Python tests (tests/python) in TOOLS_DIR, a folder of the
# build tree (the ctest fixture "python-venv" runs this):
#   TOOLS_DIR/venv    a virtual environment with numpy, pytest, VTK's wheel (the version the
#                     interoperability tests use) and PyVista, and the package built from
#                     SOURCE_DIR/python (`pip install ./python`, docs/python.md);
#   TOOLS_DIR/build   scikit-build-core's build folder, kept, so that a rebuild compiles only
#                     what changed (through ccache when it is installed).
# Usage: setup-venv.sh TOOLS_DIR SOURCE_DIR   the venv and the package
#        setup-venv.sh --packages TOOLS_DIR    the venv and its pinned packages only: the
#                                              interoperability tools (tests/interop/
#                                              setup-tools.sh) use its VTK wheel, so that the
#                                              wheel is installed once per build tree
# The pinned packages come from PyPI; they are installed again only when the stamp file naming
# their versions is missing. The package itself is built every time. Two runs at once (the
# fixtures python-venv and interop-tools) take turns through a lock file beside the venv.
set -euo pipefail
usage="usage: setup-venv.sh TOOLS_DIR SOURCE_DIR, or setup-venv.sh --packages TOOLS_DIR"
packages_only=0
if [[ ${1:-} == --packages ]]; then
  packages_only=1
  shift
fi
tools=${1:?$usage}
source=""
if [[ $packages_only == 0 ]]; then
  source=${2:?$usage}
fi
pins=(numpy==2.4.6 pytest==9.2.0 vtk==9.5.2 pyvista==0.49.3
  scikit-build-core==1.2.0 nanobind==3.1.0)
venv=$tools/venv
stamp=$venv/.tuft-python-$(printf '%s\n' "${pins[@]}" | cksum | cut -d' ' -f1)

fail() {
  echo "setup-venv.sh: $*" >&2
  exit 1
}

mkdir -p "$tools"
exec 9>"$tools/.venv.lock"
flock 9 || fail "cannot lock $tools/.venv.lock"
if [[ ! -f $stamp ]]; then
  python=""
  for candidate in /usr/bin/python3 python3; do
    if command -v "$candidate" >/dev/null 2>&1 &&
      "$candidate" -c 'import venv, ensurepip' >/dev/null 2>&1; then
      python=$candidate
      break
    fi
  done
  [[ -n $python ]] || fail "no Python 3 with the venv module (install python3-venv: ./setup.sh does)"
  rm -rf "$venv"
  echo "setup-venv.sh: creating $venv and installing ${pins[*]} from PyPI"
  "$python" -m venv "$venv" || fail "cannot create a virtual environment in $venv"
  "$venv/bin/python" -m pip install --disable-pip-version-check --no-input -q "${pins[@]}" ||
    fail "pip could not install ${pins[*]} into $venv (they come from PyPI: is the network reachable?)"
  touch "$stamp"
fi
exec 9>&- # the venv is made: the other run may go on
if [[ $packages_only == 1 ]]; then
  echo "setup-venv.sh: ${pins[*]} in $venv"
  exit 0
fi
"$venv/bin/python" -c 'import sysconfig, os, sys; sys.exit(not os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h")))' ||
  fail "Python's headers are missing (Debian package python3-dev: ./setup.sh installs it)"

# The build tools are in the venv already: no isolated build environment to download.
settings=(--config-settings=build-dir="$tools/build")
if command -v ccache >/dev/null 2>&1; then
  settings+=(--config-settings=cmake.define.CMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
echo "setup-venv.sh: pip install $source/python"
"$venv/bin/python" -m pip install --disable-pip-version-check --no-input -q --no-deps \
  --no-build-isolation "${settings[@]}" "$source/python" ||
  fail "pip install $source/python failed (its build output is above)"
"$venv/bin/python" -c 'import tuft; tuft.Project()' ||
  fail "the package was installed into $venv but cannot be imported"
echo "setup-venv.sh: tuft built from $source/python into $venv"
