#!/usr/bin/env bash
# Quick start, part two: installs what is missing, builds, and runs the tests
# through ctest (CPU, CLI and GPU-on-OSMesa tests, the fuzz corpus replays and
# the stress suite's quick subset). The full stress suite (label "stress") is
# left out unless the options select tests themselves (docs/testing.md):
#   tests/run.sh                  everything but label stress
#   tests/run.sh -L stress        the full stress suite
#   tests/run.sh -L gpu, -R Optical, ...   exactly what the options select
# Every option is passed to ctest unchanged.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ATMOSPHERE_EXTRA_PACKAGES="clang-format" "$root/scripts/setup.sh" "$root/build"
cd "$root/build"

# A label or name selection of the caller's replaces the default exclusion
# (added with it, `-L stress` would select nothing).
default_selection=(-LE '^stress$')
for arg in "$@"; do
  case "$arg" in
    -L | -LE | -R | --label-regex | --label-exclude | --tests-regex | --label-regex=* | \
      --label-exclude=* | --tests-regex=*)
      default_selection=()
      ;;
  esac
done
ctest --output-on-failure --parallel "$(nproc)" "${default_selection[@]}" "$@"
