#!/usr/bin/env bash
# The sanitizer run (docs/testing.md): builds the tests and the tools with
# AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer
# (-DATMOSPHERE_SANITIZE=ON, every UB fatal) in build-sanitize, and runs the CPU,
# CLI and GPU (OSMesa) tests there under ctest, leaving out the slowest reference
# comparisons (listed below with the reason) and the labels that test no code of
# their own (format, package) or run elsewhere (stress: tests/run.sh -L stress).
#   tests/sanitize.sh [extra ctest options, e.g. -R Params]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="${ATMOSPHERE_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
ATMOSPHERE_SETUP_INSTALL_ONLY=1 "$root/scripts/setup.sh" "$build"

# Every report fails its test: ASan and UBSan abort, LeakSanitizer (part of ASan
# here) exits non-zero; tests/sanitize/lsan.supp names the third-party leaks.
# Set before the build too: it runs each test executable to list its tests.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DATMOSPHERE_SANITIZE=ON >/dev/null
# What the tests run: the test executables, the fuzz corpus replays and the tools
# the CLI tests drive; not the benchmarks. (Every test executable, even those of
# labels left out below: one that is not built has a failing *_NOT_BUILT test.)
mapfile -t targets < <(cmake --build "$build" --target help |
  sed -n 's/^\.\.\. \(test_[A-Za-z0-9_]*\|fuzz_replay_[A-Za-z0-9_]*\|atmosphere-render\|atmosphere-demo\)$/\1/p' |
  grep -v '^test_support$' | sort -u)
((${#targets[@]})) || { echo "tests/sanitize.sh: no test targets found in $build" >&2; exit 1; }
target_args=()
for t in "${targets[@]}"; do target_args+=(--target "$t"); done
cmake --build "$build" --parallel "$(nproc)" "${target_args[@]}"


# Left out, slowest first (ctest's cost, s, of the Release build on 2 cores;
# each is 10 s or more there and several times that under the sanitizers):
# reference comparisons whose work is the double-precision reference or path
# tracer over many views (the same code the kept tests run over few), and the
# long GPU sequences that repeat the same passes:
#   GpuVsReference.*                   90, 92, 86, 32  (every view of the suite)
#   GpuMultipleScattering.SkyAgainstTheReferencePlusThePathTracer   75
#   GpuAerialPerspective.MeetsTheTargetsAgainstTheReference         54
#   GpuAerialPerspective.GlFogModesMeetTheTargets                   11
#   ScatteringOrders.ConvergesWithTheGrid                           44
#   ScatteringOrders.OrdersDecreaseAndMultipleScatteringSharesForEarth  34
#   CliBench.QuickWritesEveryFileWithTheDocumentedKeys              30  (timing runs)
#   Twilight.SunFromMinus8To2DegreesAndViewsAroundTheHorizon        26
#   MultipleScatteringReferences.PathTracerAndSuccessiveOrdersAgreeOrderByOrder  15
#   GpuContinuity.*                    13, 11  (hundreds of frames of one shader)
slow='^(GpuVsReference\.|GpuMultipleScattering\.SkyAgainstTheReferencePlusThePathTracer$'
slow+='|GpuAerialPerspective\.(MeetsTheTargetsAgainstTheReference|GlFogModesMeetTheTargets)$'
slow+='|ScatteringOrders\.(ConvergesWithTheGrid|OrdersDecreaseAndMultipleScatteringSharesForEarth)$'
slow+='|CliBench\.QuickWritesEveryFileWithTheDocumentedKeys$'
slow+='|Twilight\.SunFromMinus8To2DegreesAndViewsAroundTheHorizon$'
slow+='|MultipleScatteringReferences\.PathTracerAndSuccessiveOrdersAgreeOrderByOrder$'
slow+='|GpuContinuity\.)'
# atmosphere-demo opens a GLX window (xvfb): X11's and Mesa's GLX/DRI libraries
# leak allocations whose stacks LeakSanitizer cannot unwind (every frame but
# libasan's own is lost), so no suppression can name them. Its tests run in a
# second pass with ASan and UBSan but without leak checking.
demo='^(CliDemo\.|CliOutput\.DemoRefusesAReadOnlyScreenshot$)'
cd "$build"
ctest --output-on-failure --parallel "$(nproc)" -LE '^(format|package|stress)$' \
  -E "$slow|$demo" "$@"
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
  ctest --output-on-failure --parallel "$(nproc)" -LE '^(format|package|stress)$' -R "$demo" "$@"
