#!/usr/bin/env bash
# Installs the Debian/Ubuntu packages the project needs, only those that are missing.
# Idempotent: quick when everything is present. Used by `make run`, `make test` and CI.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libvtk9-dev libvtk9-qt-dev qtbase5-dev
  libglm-dev libopenmesh-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri libosmesa6
  python3-dev
  libassimp-dev assimp-utils python3-venv libexpat1-dev libpng-dev zlib1g-dev
  clang-14 libclang-rt-14-dev libfuzzer-14-dev valgrind
  lintian desktop-file-utils appstream shared-mime-info librsvg2-bin file binutils
)
# The glTF validator of the interoperability tests comes from npm; any Node.js with npm will
# do (Debian's, or one installed otherwise), so Debian's is only asked for when there is none.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  echo "setup.sh: this system has no apt-get/dpkg; install these packages (or their equivalents) by hand:" >&2
  printf '  %s\n' "${packages[@]}" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "setup.sh: installing ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null 2>&1 || { echo "setup.sh: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
