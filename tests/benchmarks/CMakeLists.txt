# Google Benchmark programs, one per bench_*.cpp; run by hand or by
# tests/benchmarks/run.sh, never as timed tests.
find_package(benchmark REQUIRED)
file(GLOB ATMOSPHERE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
file(GLOB ATMOSPHERE_BENCH_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
# The GPU benchmarks' shared timing (support/gpu_timing.h).
add_library(atmosphere_bench_support STATIC ${ATMOSPHERE_BENCH_SUPPORT})
target_include_directories(atmosphere_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(atmosphere_bench_support PUBLIC atmosphere_test_support benchmark::benchmark)
atmosphere_warnings(atmosphere_bench_support)
foreach(source ${ATMOSPHERE_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE atmosphere_bench_support)
  target_compile_definitions(${name} PRIVATE ATMOSPHERE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  atmosphere_warnings(${name})
endforeach()
