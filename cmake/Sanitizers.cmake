# Instrumented builds of the project's own code (tests/sanitize.sh, tests/fuzz/run_fuzzer.sh;
# docs/testing.md). The flags go on every target defined after this file is included, i.e.
# the library, the tools and the tests; the Debian libraries they link (Mesa, GLFW, OpenEXR)
# are not rebuilt, so their frames are uninstrumented and their leaks are suppressed at run
# time (tests/sanitize/lsan.supp), not here.
#
# ATMOSPHERE_SANITIZE: AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer,
#   every UB report fatal (-fno-sanitize-recover=all) so that ctest sees a failure, not a
#   line in a log. gcc or clang.
# ATMOSPHERE_FUZZ: the libFuzzer targets of tests/fuzz (clang only); implies the sanitizers
#   and adds libFuzzer's coverage instrumentation to every target.
option(ATMOSPHERE_SANITIZE "Build with AddressSanitizer, LeakSanitizer and UBSan" OFF)
option(ATMOSPHERE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)

if(ATMOSPHERE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ATMOSPHERE_FUZZ=ON needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++ (tests/fuzz/run_fuzzer.sh does)")
  endif()
  set(ATMOSPHERE_SANITIZE ON CACHE BOOL "Build with AddressSanitizer, LeakSanitizer and UBSan" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(ATMOSPHERE_SANITIZE)
  # -g1: line tables for the reports' stacks at a fraction of -g's compile time;
  # frame pointers: whole stacks from the fast unwinder (leak reports use it).
  set(ATMOSPHERE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                                 -fno-omit-frame-pointer -g1)
  add_compile_options(${ATMOSPHERE_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()
