#!/usr/bin/env bash
# Builds the libFuzzer binaries with clang (-fsanitize=fuzzer,address,undefined)
# in build-fuzz and runs one target for SECONDS, starting from the saved corpus
# tests/fuzz/corpus/TARGET (read only) and adding what it finds to
# build-fuzz/corpus/TARGET; crashes, leaks and slow inputs are written to
# build-fuzz/findings/TARGET/ (see docs/testing.md for how to minimise them
# into the saved corpus).
#   tests/fuzz/run_fuzzer.sh TARGET SECONDS [extra libFuzzer options]
#   TARGET: params (parameter and fog files, check_json_syntax) or sweep_spec
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
usage() {
  echo "usage: $0 TARGET SECONDS [libFuzzer options]; TARGET: params or sweep_spec" >&2
  exit 2
}
(($# >= 2)) || usage
target=$1 seconds=$2
shift 2
case "$target" in params | sweep_spec) ;; *) usage ;; esac
[[ "$seconds" =~ ^[0-9]+$ ]] || usage

# Debian's clang and its runtime (libFuzzer, the sanitizers): scripts/setup.sh
# installs what is missing; then only the fuzz target is built.
build="${ATMOSPHERE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
ATMOSPHERE_EXTRA_PACKAGES="clang libclang-rt-dev" ATMOSPHERE_SETUP_INSTALL_ONLY=1 \
  "$root/scripts/setup.sh" "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DATMOSPHERE_FUZZ=ON >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target "fuzz_$target"

corpus="$build/corpus/$target"
findings="$build/findings/$target"
mkdir -p "$corpus" "$findings"
# Errors stop the run with a stack (symbolised), UB included; Mesa is not
# loaded by either target, so no leak suppression is needed here.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# -max_len: parameter files are a few KB (earth.json is 3.6 KB), specs far less;
#   64 KB leaves room for deep nesting and long keys, the known costly shapes.
# -timeout: one input well above a second is a slow input (a spec's points are
#   each checked, so the sweep target gets more).
# -rss_limit_mb: an input that makes the reader take over 2 GB is a finding.
timeout=5
[ "$target" = sweep_spec ] && timeout=20
cd "$build"
exec "$build/tests/fuzz/fuzz_$target" "$corpus" "$root/tests/fuzz/corpus/$target" \
  -dict="$root/tests/fuzz/$target.dict" -max_len=65536 -timeout="$timeout" -rss_limit_mb=2048 \
  -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$findings/" "$@"
