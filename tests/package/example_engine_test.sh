#!/usr/bin/env bash
# The example engine against the installed package (ctest: package_example_engine,
# label "package"):
#   1. install the already built project into a temporary prefix and build
#      examples/engine against that prefix alone (install_and_build.sh);
#   2. run it headless, from an empty directory, for 2 frames at 320x180, with
#      its screenshot and probe file, once with the context's reversed Z (OpenGL
#      4.5 on llvmpipe) and once with OpenGL's standard depth (the 3.3 path),
#      and check each with check_example_engine: the sky where there is no
#      geometry, attenuated geometry (aerial perspective) where there is;
#   3. the same with --no-aerial-perspective must fail that check (the check can
#      fail);
#   4. the example's exit codes: 2 for a bad flag, 1 (and no file) for a
#      screenshot it cannot write.
# The screenshots and probe files are kept in ATMOSPHERE_BUILD_DIR/test-output/
# example_engine/.
#
#   example_engine_test.sh ATMOSPHERE_BUILD_DIR ATMOSPHERE_SOURCE_DIR CHECKER
set -euo pipefail

if [[ $# -ne 3 ]]; then
  echo "usage: example_engine_test.sh ATMOSPHERE_BUILD_DIR ATMOSPHERE_SOURCE_DIR CHECKER" >&2
  exit 2
fi
build=$(cd "$1" && pwd -P)
source=$(cd "$2" && pwd -P)
checker=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/atmosphere-example-engine.XXXXXX")
trap 'rm -rf "$work"' EXIT
output=$build/test-output/example_engine
rm -rf "$output"
mkdir -p "$output" "$work/run"

step() { echo; echo "== $*"; }
die() { echo "example_engine_test.sh: $*" >&2; exit 1; }

step "1. install into $work/prefix and build examples/engine against it"
"$source/tests/package/install_and_build.sh" "$work/prefix" "$build" "$source/examples/engine" \
  "$work/engine-build"
engine=$work/engine-build/atmosphere-example-engine
[[ -x $engine ]] || die "the build made no $engine"

run_and_check() {  # run_and_check NAME [engine flags...]: 0 when the check passes
  local name=$1
  shift
  (cd "$work/run" && "$engine" --headless --frames 2 --size 320x180 \
    --screenshot "$name.png" --probes "$name.json" "$@") || die "$name: the engine failed"
  cp "$work/run/$name.png" "$work/run/$name.json" "$output/"
  "$checker" "$output/$name.png" "$output/$name.json"
}

step "2. the screenshot, reversed Z where the context has it"
run_and_check auto
grep -q '"depth": "reversed-z"' "$output/auto.json" ||
  echo "(this context has no glClipControl: the default run used standard depth)"
step "2. the screenshot, standard depth"
run_and_check standard --depth standard
grep -q '"depth": "standard"' "$output/standard.json" || die "--depth standard did not use it"

step "3. without aerial perspective the check must fail"
set +e
run_and_check no_aerial_perspective --no-aerial-perspective
check_code=$?
set -e
[[ $check_code -eq 1 ]] ||
  die "check_example_engine exited $check_code on a frame without aerial perspective, not 1"

step "4. exit codes"
set +e
(cd "$work/run" && "$engine" --headless --size 0x4) 2>"$work/usage.txt"
usage_code=$?
(cd "$work/run" && "$engine" --headless --screenshot "$work/missing/shot.png") >/dev/null 2>&1
failure_code=$?
set -e
[[ $usage_code -eq 2 ]] || die "--size 0x4 exited $usage_code, not 2"
grep -q -- "--size '0x4'" "$work/usage.txt" || die "the usage error does not name --size: $(cat "$work/usage.txt")"
[[ $failure_code -eq 1 ]] || die "an unwritable screenshot exited $failure_code, not 1"
[[ ! -e $work/missing/shot.png ]] || die "an unwritable screenshot left a file"
echo "example_engine_test.sh: all passed"
