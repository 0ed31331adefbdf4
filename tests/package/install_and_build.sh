#!/usr/bin/env bash
# Installs an already built atmosphere into PREFIX and builds a consumer project
# against that prefix alone (CMAKE_PREFIX_PATH=PREFIX, no package registry, no
# CMAKE_PREFIX_PATH or atmosphere_DIR from the environment), failing if CMake
# found the package anywhere else. Used by tests/package/package_test.sh and by
# examples that consume the installed package.
#
#   install_and_build.sh PREFIX ATMOSPHERE_BUILD_DIR CONSUMER_SOURCE_DIR CONSUMER_BUILD_DIR
#                        [extra cmake arguments for the consumer...]
#
# The consumer's build directory is configured afresh (its old CMakeCache.txt is
# removed) with the C++ compiler and build type of ATMOSPHERE_BUILD_DIR. The
# consumer is built, not run. Installing does not build: build atmosphere first.
# Exit status: 0 built, 1 a step failed, 2 usage.
set -euo pipefail

usage() {
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" >&2
  exit 2
}
[[ $# -ge 4 ]] || usage
prefix=$1
atmosphere_build=$2
consumer_source=$3
consumer_build=$4
shift 4
if [[ ! -f $atmosphere_build/CMakeCache.txt ]]; then
  echo "install_and_build.sh: $atmosphere_build is not a CMake build directory of atmosphere" >&2
  exit 2
fi
if [[ ! -f $consumer_source/CMakeLists.txt ]]; then
  echo "install_and_build.sh: $consumer_source has no CMakeLists.txt" >&2
  exit 2
fi

cache_value() {  # cache_value NAME: a value of atmosphere's CMakeCache.txt
  sed -n "s/^$1:[A-Z]*=//p" "$atmosphere_build/CMakeCache.txt" | head -n 1
}
cxx=$(cache_value CMAKE_CXX_COMPILER)
build_type=$(cache_value CMAKE_BUILD_TYPE)

mkdir -p "$prefix" "$consumer_build"
prefix=$(cd "$prefix" && pwd -P)
echo "install_and_build.sh: installing $atmosphere_build into $prefix"
cmake --install "$atmosphere_build" --prefix "$prefix" >"$consumer_build/install.log" ||
  { cat "$consumer_build/install.log" >&2; exit 1; }

rm -f "$consumer_build/CMakeCache.txt"
echo "install_and_build.sh: configuring $consumer_source in $consumer_build"
env -u CMAKE_PREFIX_PATH -u atmosphere_DIR -u atmosphere_ROOT \
  cmake -S "$consumer_source" -B "$consumer_build" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE="${build_type:-Release}" \
  -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF \
  "$@"

# The package must come from the prefix, not from the build or source tree or a
# system-wide installation.
found=$(sed -n 's/^atmosphere_DIR:[A-Z]*=//p' "$consumer_build/CMakeCache.txt")
found_real=$(cd "$found" 2>/dev/null && pwd -P || echo "$found")
case $found_real in
  "$prefix"/*) ;;
  *)
    echo "install_and_build.sh: the consumer found atmosphere in '$found', not in $prefix" >&2
    exit 1
    ;;
esac

cmake --build "$consumer_build" --parallel 2
