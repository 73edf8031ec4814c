#!/usr/bin/env bash
# Installs every Debian 12 package that Voussoir's build, tests and viewer need.
# The single source of truth for dependencies: README commands and .ci/run call it.
# Does nothing (and needs no root) when every package is already installed.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ccache
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libeigen3-dev libsuitesparse-dev
  # OpenBLAS (serial: no threads of its own on a shared machine) as the BLAS
  # behind CHOLMOD's supernodal factorisations: Debian's ATLAS is built for
  # generic x86-64, OpenBLAS picks the CPU's kernels at run time; the
  # rigid-block LP's barrier on the 1,214-block vault is ~1.8x faster with it
  # (docs/stability.md).
  libopenblas0-serial
  libceres-dev libgoogle-glog-dev libgflags-dev
  libopenmesh-dev
  libglfw3-dev libglm-dev libosmesa6-dev python3-glad
  libimgui-dev libstb-dev libtinygltf-dev nlohmann-json3-dev
  libmuparser-dev libcli11-dev
  coinor-libclp-dev libbullet-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsimdjson-dev
  clang libfuzzer-14-dev libclang-rt-14-dev
  xvfb xauth xdotool x11-utils imagemagick
  fonts-dejavu-core
  python3-venv
)
# npm runs the Khronos glTF validator in the tests. Some machines ship Node.js
# with its own npm (a nodejs package that conflicts with Debian's npm): keep it.
command -v npm >/dev/null || PACKAGES+=(nodejs npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to apt-get install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
