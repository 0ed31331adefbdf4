#!/usr/bin/env bash
# Quick start, part two: installs what is missing, builds, and runs every test
# through ctest (CPU, CLI and GPU-on-OSMesa tests).
#   tests/run.sh [extra ctest options, e.g. -L gpu or -R Optical]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ATMOSPHERE_EXTRA_PACKAGES="clang-format" "$root/scripts/setup.sh" "$root/build"
cd "$root/build"
ctest --output-on-failure --parallel "$(nproc)" "$@"
