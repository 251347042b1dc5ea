#!/usr/bin/env bash
# Makes the Python environment of the Python tests (tests/python) in TOOLS_DIR, a folder of the
# build tree (the ctest fixture "python-venv" runs this):
#   TOOLS_DIR/venv    a virtual environment with numpy, pytest, VTK's wheel (the version the
#                     interoperability tests use) and PyVista, and the package built from
#                     SOURCE_DIR/python (`pip install ./python`, docs/python.md);
#   TOOLS_DIR/build   scikit-build-core's build folder, kept, so that a rebuild compiles only
#                     what changed (through ccache when it is installed).
# Usage: setup-venv.sh TOOLS_DIR SOURCE_DIR
# The pinned packages come from PyPI (pip's cache, shared with the interoperability tools'
# venv, keeps the VTK wheel from being downloaded twice); they are installed again only when
# the stamp file naming their versions is missing. The package itself is built every time.
set -euo pipefail
tools=${1:?usage: setup-venv.sh TOOLS_DIR SOURCE_DIR}
source=${2:?usage: setup-venv.sh TOOLS_DIR SOURCE_DIR}
pins=(numpy==2.4.6 pytest==9.2.0 vtk==9.5.2 pyvista==0.49.3
  scikit-build-core==1.2.0 nanobind==3.1.0)
venv=$tools/venv
stamp=$venv/.tuft-python-$(printf '%s\n' "${pins[@]}" | cksum | cut -d' ' -f1)

fail() {
  echo "setup-venv.sh: $*" >&2
  exit 1
}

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
