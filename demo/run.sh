#!/usr/bin/env bash
# Quick start, part one: installs what is missing, builds atmosphere-render, and
# renders the default sky (the earth preset, sun 10 degrees up, all-sky fisheye,
# GPU backend on OSMesa) to ./sky.png.
#   demo/run.sh [atmosphere-render render options, e.g. --camera equirect -o eq.png]
# With --interactive first, it builds and starts the interactive demo instead
# (a window: needs a display, or run it under xvfb-run; docs/demo.md):
#   demo/run.sh --interactive [atmosphere-demo options, e.g. --sun-elevation 5 --fog exp]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

if [ "${1:-}" = "--interactive" ]; then
  shift
  "$root/scripts/setup.sh" "$root/build" atmosphere-demo
  exec "$root/build/demo/atmosphere-demo" "$@"
fi

"$root/scripts/setup.sh" "$root/build" atmosphere-render

# The output is ./sky.png unless the options name one.
args=("$@")
out=""
for ((i = 0; i < ${#args[@]}; ++i)); do
  case "${args[i]}" in
    -o | --output) out=${args[i + 1]:-} ;;
    --output=*) out=${args[i]#--output=} ;;
  esac
done
if [ -z "$out" ]; then
  out="$PWD/sky.png"
  args+=(-o "$out")
fi
"$root/build/demo/atmosphere-render" render "${args[@]}"
echo "atmosphere: rendered the sky to $out"
