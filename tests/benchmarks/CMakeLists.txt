# Google Benchmark programs, one per bench_*.cpp; run by hand or by
# tests/benchmarks/run.sh, never as timed tests.
find_package(benchmark REQUIRED)
file(GLOB ATMOSPHERE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${ATMOSPHERE_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE atmosphere_test_support benchmark::benchmark)
  atmosphere_warnings(${name})
endforeach()
