#!/usr/bin/env bash
# Shared by demo/run.sh and tests/run.sh: installs the Debian 12 packages the
# build needs when any is missing (apt-get, through sudo when not root), then
# configures and builds Release on every core. Idempotent: a second run installs
# nothing and rebuilds only what changed.
#   scripts/setup.sh BUILD_DIR [TARGET...]   (no target: build everything)
# ATMOSPHERE_SETUP_INSTALL_ONLY=1: install, then stop (for scripts that configure
# their own build, e.g. tests/sanitize.sh, tests/fuzz/run_fuzzer.sh).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-"$root/build"}
shift || true
targets=()
for target in "$@"; do targets+=(--target "$target"); done

packages=(
  build-essential cmake pkg-config
  libglm-dev libstb-dev libosmesa6-dev libgl-dev libglfw3-dev
  nlohmann-json3-dev libcli11-dev
  libopenexr-dev libimgui-dev xvfb xauth
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
)
# Callers may need more (tests/run.sh: clang-format, for the formatting check).
read -r -a extra <<<"${ATMOSPHERE_EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]})); then
  echo "atmosphere: installing missing Debian packages: ${missing[*]}" >&2
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "atmosphere: need root or sudo to install ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

[ "${ATMOSPHERE_SETUP_INSTALL_ONLY:-}" = 1 ] && exit 0
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)" "${targets[@]}"
