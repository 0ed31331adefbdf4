#!/usr/bin/env bash
# Regenerates the golden snapshots in tests/golden/ (PFM + PNG per view) from the
# current renderer on OSMesa. Review the PNGs before committing them.
#   tests/regenerate_goldens.sh [build-dir]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build"}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target test_gpu_golden -j"$(nproc)"
ATMOSPHERE_REGENERATE_GOLDENS=1 "$build/tests/test_gpu_golden"
echo "goldens written to $root/tests/golden/"
