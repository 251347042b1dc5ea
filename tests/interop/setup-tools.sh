#!/usr/bin/env bash
# Installs the readers the interoperability tests prove our files with, into TOOLS_DIR (a
# folder inside the build tree; the ctest fixture "interop-tools" runs this):
#   VENV_TOOLS_DIR/venv  the Python tests' virtual environment (tests/python/setup-venv.sh
#                    --packages, one per build tree) with VTK's wheel (vtk==9.5.2): its readers
#                    open .vtp/.ply/.obj/.stl, and it renders through OSMesa (Debian's
#                    libosmesa6) where there is no X server at all;
#   TOOLS_DIR/node   the Khronos glTF validator (npm gltf-validator 2.0.0-dev.3.10);
#   TOOLS_DIR/three-vrm  three.js (npm three 0.187.0) with pixiv's VRMC_springBone runtime
#                    (npm @pixiv/three-vrm-springbone 3.5.5): the engine an exported .glb's
#                    spring bones are swung in (three-vrm/swing.mjs).
# Usage: setup-tools.sh TOOLS_DIR VENV_TOOLS_DIR
# Idempotent and quick when done: a stamp file per tool records its pinned version, and a tool
# is reinstalled only when its stamp is missing or names another version. Both come from
# their package registries (PyPI, npm), so the first run needs the network; without it this
# fails with a message saying what is missing, and so do the tests that need the tools.
set -euo pipefail
tools=${1:?usage: setup-tools.sh TOOLS_DIR VENV_TOOLS_DIR}
venv_tools=${2:?usage: setup-tools.sh TOOLS_DIR VENV_TOOLS_DIR}
vtk_version=9.5.2
validator_version=2.0.0-dev.3.10
three_version=0.187.0
springbone_version=3.5.5
mkdir -p "$tools"

fail() {
  echo "setup-tools.sh: $*" >&2
  exit 1
}

# --- VTK's Python wheel: in the venv of the Python tests --------------------------------------
# setup-venv.sh pins the same vtk==$vtk_version; it makes the venv only when its stamp is
# missing, and waits for a run of its own that is making it.
"$(dirname "$0")/../python/setup-venv.sh" --packages "$venv_tools" ||
  fail "could not make the Python environment in $venv_tools (its message is above)"
venv=$venv_tools/venv
"$venv/bin/python" -c 'import sys, importlib.metadata as m, vtkmodules.vtkCommonCore
sys.exit(m.version("vtk") != sys.argv[1])' "$vtk_version" ||
  fail "$venv has no vtk==$vtk_version that can be imported (tests/python/setup-venv.sh pins it)"
# grep reads the whole list: with pipefail, `grep -q` quitting at the first match could make
# ldconfig die of SIGPIPE and the check fail with the library installed.
if ! ldconfig -p 2>/dev/null | grep 'libOSMesa\.so' >/dev/null; then
  fail "libOSMesa is not installed (Debian package libosmesa6: ./setup.sh installs it)"
fi

# --- The Khronos glTF validator ---------------------------------------------------------------
node_dir=$tools/node
stamp=$node_dir/.tuft-gltf-validator-$validator_version
if [[ ! -f $stamp ]]; then
  command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 ||
    fail "Node.js and npm are needed for the glTF validator (./setup.sh installs them)"
  rm -rf "$node_dir"
  mkdir -p "$node_dir"
  echo "setup-tools.sh: installing gltf-validator@$validator_version from npm into $node_dir"
  npm install --prefix "$node_dir" --no-audit --no-fund --no-save --loglevel=error \
    "gltf-validator@$validator_version" >/dev/null ||
    fail "npm could not install gltf-validator@$validator_version (it comes from the npm registry: is the network reachable?)"
  [[ -f $node_dir/node_modules/gltf-validator/package.json ]] ||
    fail "npm reported success but $node_dir/node_modules/gltf-validator is missing"
  touch "$stamp"
fi
# --- three.js and three-vrm's spring bones ---------------------------------------------------
three_dir=$tools/three-vrm
stamp=$three_dir/.tuft-three-$three_version-springbone-$springbone_version
if [[ ! -f $stamp ]]; then
  command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 ||
    fail "Node.js and npm are needed for three.js and three-vrm (./setup.sh installs them)"
  rm -rf "$three_dir"
  mkdir -p "$three_dir"
  echo "setup-tools.sh: installing three@$three_version and @pixiv/three-vrm-springbone@$springbone_version from npm into $three_dir"
  npm install --prefix "$three_dir" --no-audit --no-fund --no-save --loglevel=error \
    "three@$three_version" "@pixiv/three-vrm-springbone@$springbone_version" >/dev/null ||
    fail "npm could not install three@$three_version and @pixiv/three-vrm-springbone@$springbone_version (they come from the npm registry: is the network reachable?)"
  for package in three @pixiv/three-vrm-springbone; do
    [[ -f $three_dir/node_modules/$package/package.json ]] ||
      fail "npm reported success but $three_dir/node_modules/$package is missing"
  done
  touch "$stamp"
fi
echo "setup-tools.sh: vtk $vtk_version in $venv, gltf-validator $validator_version in $node_dir, three $three_version and three-vrm-springbone $springbone_version in $three_dir"
