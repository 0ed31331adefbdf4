# Fuzz targets (docs/testing.md): each fuzz_<target>.cpp is one
# LLVMFuzzerTestOneInput. Every build makes fuzz_replay_<target> (the target and
# replay_main.cpp, with the build's own compiler) and runs it over the saved
# corpus corpus/<target>/ as the ctest test fuzz_replay_<target> (label cpu);
# with ATMOSPHERE_FUZZ=ON (clang, tests/fuzz/run_fuzzer.sh) it also makes the
# libFuzzer binary fuzz_<target>.

# The sweep spec parser and what it needs from atmosphere-render: its render
# settings and the backends (their check_options is part of checking a spec; the
# backends register themselves from static initialisers, so they are linked as
# sources, not from a static library that would drop them).
set(ATMOSPHERE_FUZZ_SWEEP_SOURCES
    ${PROJECT_SOURCE_DIR}/demo/atmosphere_render/sweep_spec.cpp
    ${PROJECT_SOURCE_DIR}/demo/atmosphere_render/render_setup.cpp
    ${PROJECT_SOURCE_DIR}/demo/atmosphere_render/environment_output.cpp
    ${PROJECT_SOURCE_DIR}/demo/atmosphere_render/backend.cpp
    ${PROJECT_SOURCE_DIR}/demo/atmosphere_render/backend_gpu.cpp
    ${PROJECT_SOURCE_DIR}/demo/atmosphere_render/backend_reference.cpp)

find_package(CLI11 REQUIRED)

set(ATMOSPHERE_FUZZ_TARGETS params)
if(TARGET atmosphere_render_support)
  list(APPEND ATMOSPHERE_FUZZ_TARGETS sweep_spec)
endif()

foreach(target ${ATMOSPHERE_FUZZ_TARGETS})
  set(sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  set(libraries atmosphere::atmosphere)
  if(target STREQUAL "sweep_spec")
    list(APPEND sources ${ATMOSPHERE_FUZZ_SWEEP_SOURCES})
    list(APPEND libraries atmosphere_render_support atmosphere::headless CLI11::CLI11)
  endif()

  add_executable(fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp ${sources})
  target_link_libraries(fuzz_replay_${target} PRIVATE ${libraries})
  atmosphere_warnings(fuzz_replay_${target})
  add_test(NAME fuzz_replay_${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS "cpu" TIMEOUT 300)

  if(ATMOSPHERE_FUZZ)
    add_executable(fuzz_${target} ${sources})
    target_link_libraries(fuzz_${target} PRIVATE ${libraries})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    atmosphere_warnings(fuzz_${target})
  endif()
endforeach()
