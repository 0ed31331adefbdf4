# The stress suite (issue 11): the corners of the stability envelope
# (stress_corners.cpp, docs/stability.md) on the CPU (float shader maths and the
# double reference) and on the GPU (full frames on OSMesa). Each test source is
# compiled once and linked twice: with stress_scale_quick.cpp into a quick
# subset that runs with the other tests (labels cpu and gpu, tests/run.sh), and
# with stress_scale_full.cpp into the full suite (label "stress", run by CI).
foreach(part cpu gpu)
  add_library(atmosphere_stress_${part} OBJECT stress_${part}.cpp stress_corners.cpp)
  target_link_libraries(atmosphere_stress_${part} PRIVATE atmosphere_test_support GTest::gtest)
  atmosphere_warnings(atmosphere_stress_${part})
endforeach()

function(atmosphere_stress_test name part scale labels)
  add_executable(${name} $<TARGET_OBJECTS:atmosphere_stress_${part}> stress_scale_${scale}.cpp)
  target_link_libraries(${name} PRIVATE atmosphere_test_support GTest::gtest_main)
  atmosphere_warnings(${name})
  # The quick and full executables run the same tests: the prefix keeps their
  # ctest names apart.
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${labels}" TIMEOUT 900)
endfunction()

atmosphere_stress_test(test_stress_quick cpu quick cpu)
atmosphere_stress_test(test_gpu_stress_quick gpu quick gpu)
atmosphere_stress_test(test_stress_full cpu full stress)
atmosphere_stress_test(test_gpu_stress_full gpu full stress)
