#!/usr/bin/env bash
# Quick start, part one: installs what is missing, builds, and renders the
# default sky (the earth preset, sun 10 degrees up, all-sky fisheye) to sky.png.
#   demo/run.sh [extra atmosphere-render render options]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" "$root/build"
out="$PWD/sky.png"
"$root/build/demo/atmosphere-render" render -o "$out" "$@"
echo "atmosphere: rendered the default sky to $out"
