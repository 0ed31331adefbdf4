#!/usr/bin/env bash
# Regenerates the golden snapshots in tests/golden/ (PFM + PNG per view) from the
# current renderer on OSMesa: the sky views (test_gpu_golden) and the demo scene
# drawn by atmosphere-render (test_gpu_scene_golden). Review the PNGs before
# committing them.
#   tests/regenerate_goldens.sh [build-dir]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build"}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
for test in test_gpu_golden test_gpu_scene_golden; do
  # One target at a time (test_gpu_scene_golden also builds atmosphere-render).
  cmake --build "$build" --target "$test" -j"$(nproc)"
  ATMOSPHERE_REGENERATE_GOLDENS=1 "$build/tests/$test"
done
echo "goldens written to $root/tests/golden/"
