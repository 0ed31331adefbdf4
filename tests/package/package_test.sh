#!/usr/bin/env bash
# The package test (ctest label "package"): installs the already built project
# into a temporary prefix and checks what a consumer sees.
#   1. the installed files: headers (with version.h, none including GL), the
#      libraries (a SONAME for a shared build), the CMake package, pkg-config files;
#   2. tests/package/consumer built with find_package(atmosphere CONFIG) against
#      that prefix alone, without and with the headless component, each run from
#      an empty working directory with the source and build trees hidden (a
#      private mount namespace, where unshare allows it): the library needs no
#      file at run time;
#   3. the same main.cpp built with pkg-config (atmosphere, atmosphere-headless);
#   4. tests/package/subdirectory_consumer configured with add_subdirectory and
#      with FetchContent (and ATMOSPHERE_BUILD_HEADLESS=OFF): library targets only.
#
#   package_test.sh ATMOSPHERE_BUILD_DIR ATMOSPHERE_SOURCE_DIR
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: package_test.sh ATMOSPHERE_BUILD_DIR ATMOSPHERE_SOURCE_DIR" >&2
  exit 2
fi
build=$(cd "$1" && pwd -P)
source=$(cd "$2" && pwd -P)
here=$source/tests/package
work=$(mktemp -d "${TMPDIR:-/tmp}/atmosphere-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

step() { echo; echo "== $*"; }
die() { echo "package_test.sh: $*" >&2; exit 1; }

cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt" | head -n 1; }
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:[A-Z]*=//p' "$build/CMakeCache.txt")
[[ -n $version ]] || version=$(grep -o 'project(atmosphere VERSION [0-9.]*' "$source/CMakeLists.txt" | awk '{print $3}')
headless=$(cache_value ATMOSPHERE_BUILD_HEADLESS)
cxx=$(cache_value CMAKE_CXX_COMPILER)

# Runs a program from an empty directory with the source and build trees hidden
# behind empty tmpfs mounts, when the kernel lets this user do that.
hide_trees=no
if [[ $work != "$source"/* && $work != "$build"/* ]] &&
  unshare -rm sh -c "mount -t tmpfs none '$source'" 2>/dev/null; then
  hide_trees=yes
fi
run_isolated() {  # run_isolated DIR PROGRAM
  mkdir -p "$1"
  if [[ $hide_trees == yes ]]; then
    (cd "$1" && unshare -rm sh -c \
      "mount -t tmpfs none '$source' && mount -t tmpfs none '$build' 2>/dev/null; exec '$2'")
  else
    (cd "$1" && "$2")
  fi
}

step "1. install into $prefix and build tests/package/consumer with find_package"
"$here/install_and_build.sh" "$prefix" "$build" "$here/consumer" "$work/consumer-build"

step "installed files"
libdir=$(dirname "$(find "$prefix" -name atmosphereConfig.cmake -path '*/cmake/atmosphere/*')")
libdir=${libdir%/cmake/atmosphere}
for file in include/atmosphere/version.h include/atmosphere/renderer.h \
  "${libdir#"$prefix"/}/cmake/atmosphere/atmosphereConfig.cmake" \
  "${libdir#"$prefix"/}/cmake/atmosphere/atmosphereConfigVersion.cmake" \
  "${libdir#"$prefix"/}/cmake/atmosphere/atmosphere-targets.cmake" \
  "${libdir#"$prefix"/}/pkgconfig/atmosphere.pc"; do
  [[ -f $prefix/$file ]] || die "not installed: $file"
done
if [[ $headless == ON ]]; then
  for file in include/atmosphere/headless.h "${libdir#"$prefix"/}/pkgconfig/atmosphere-headless.pc" \
    "${libdir#"$prefix"/}/cmake/atmosphere/atmosphere-headless-targets.cmake"; do
    [[ -f $prefix/$file ]] || die "not installed: $file"
  done
fi
# Shaders and data are compiled in: nothing else may be installed.
unexpected=$(cd "$prefix" && find . -type f ! -path './include/atmosphere/*.h' \
  ! -path "./${libdir#"$prefix"/}/*" | sort)
[[ -z $unexpected ]] || die "unexpected installed files (shaders and data are embedded): $unexpected"
cmake -DHEADER_DIR="$prefix/include/atmosphere" -P "$here/check_public_includes.cmake"
grep -q 'INTERFACE_COMPILE_FEATURES "cxx_std_17"' "$libdir/cmake/atmosphere/atmosphere-targets.cmake" ||
  die "atmosphere::atmosphere does not carry its C++17 requirement (cxx_std_17)"
if [[ -f $libdir/libatmosphere.so ]]; then
  soversion=$(echo "$version" | awk -F. '$1 == 0 { print $1 "." $2; next } { print $1 }')
  for library in atmosphere atmosphere_headless; do
    [[ -f $libdir/lib$library.so ]] || continue
    soname=$(readelf -d "$libdir/lib$library.so" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
    [[ $soname == "lib$library.so.$soversion" ]] ||
      die "lib$library.so has SONAME '$soname', expected lib$library.so.$soversion"
    [[ -f $libdir/lib$library.so.$version ]] || die "lib$library.so.$version is not installed"
    echo "lib$library.so: SONAME $soname"
  done
fi

step "2. run the consumer (empty working directory; source and build trees hidden: $hide_trees)"
output=$(run_isolated "$work/run" "$work/consumer-build/atmosphere_consumer")
echo "$output"
grep -qx "atmosphere $version (headers $version)" <<<"$output" ||
  die "the consumer did not report version $version"

if [[ $headless == ON ]]; then
  step "the consumer with COMPONENTS headless"
  "$here/install_and_build.sh" "$prefix" "$build" "$here/consumer" "$work/consumer-headless-build" \
    -DCONSUMER_HEADLESS=ON
  run_isolated "$work/run-headless" "$work/consumer-headless-build/atmosphere_consumer"
fi

step "3. build with pkg-config"
if command -v pkg-config >/dev/null; then
  export PKG_CONFIG_PATH=$libdir/pkgconfig
  [[ $(pkg-config --modversion atmosphere) == "$version" ]] || die "pkg-config --modversion atmosphere"
  # shellcheck disable=SC2046
  "$cxx" -std=c++17 -O1 -o "$work/pc-consumer" "$here/consumer/main.cpp" \
    $(pkg-config --cflags --libs atmosphere)
  LD_LIBRARY_PATH=$libdir run_isolated "$work/run-pc" "$work/pc-consumer" | tail -n 1
  if [[ $headless == ON ]]; then
    # shellcheck disable=SC2046
    "$cxx" -std=c++17 -O1 -DCONSUMER_HEADLESS=1 -o "$work/pc-consumer-headless" \
      "$here/consumer/main.cpp" $(pkg-config --cflags --libs atmosphere-headless)
    LD_LIBRARY_PATH=$libdir run_isolated "$work/run-pc-headless" "$work/pc-consumer-headless" |
      tail -n 1
  fi
else
  echo "pkg-config is not installed: skipped"
fi

step "4. add_subdirectory and FetchContent: library targets only"
env -u CMAKE_PREFIX_PATH cmake -S "$here/subdirectory_consumer" -B "$work/subdirectory" \
  -DCMAKE_CXX_COMPILER="$cxx" -DATMOSPHERE_SOURCE_DIR="$source" >"$work/subdirectory.log" ||
  { cat "$work/subdirectory.log" >&2; die "the add_subdirectory consumer failed to configure"; }
grep 'as a subproject' "$work/subdirectory.log"
env -u CMAKE_PREFIX_PATH cmake -S "$here/subdirectory_consumer" -B "$work/fetchcontent" \
  -DCMAKE_CXX_COMPILER="$cxx" -DATMOSPHERE_SOURCE_DIR="$source" -DCONSUMER_USE_FETCHCONTENT=ON \
  -DATMOSPHERE_BUILD_HEADLESS=OFF >"$work/fetchcontent.log" ||
  { cat "$work/fetchcontent.log" >&2; die "the FetchContent consumer failed to configure"; }
grep 'as a subproject' "$work/fetchcontent.log"

echo
echo "package_test.sh: ok"
