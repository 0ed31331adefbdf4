# One GoogleTest executable per tests/test_*.cpp file (one file per unit under
# test). Files named test_gpu_*.cpp need an OSMesa context and get the "gpu" label;
# files named test_cli_*.cpp drive the tools (atmosphere-render, atmosphere-demo)
# and get "cli".
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB ATMOSPHERE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB ATMOSPHERE_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)

add_library(atmosphere_test_support STATIC ${ATMOSPHERE_TEST_SUPPORT})
# shaders/shared is on the path for the nested includes of the test-only GLSL
# (support/shader_test_functions.glsl) when it is compiled as C++.
target_include_directories(atmosphere_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/atmosphere/src ${PROJECT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/shaders/shared)
target_link_libraries(atmosphere_test_support PUBLIC atmosphere::atmosphere atmosphere::headless
                                                     GTest::gtest nlohmann_json::nlohmann_json)
atmosphere_warnings(atmosphere_test_support)

# Tests that link atmosphere-render's support library: its demo scene and camera
# (their geometry, to know where the scene is in an image) and its snapshot
# check; built only with the demo.
set(ATMOSPHERE_SCENE_TESTS test_demo_scene test_scene_camera test_cli_render test_cli_demo
    test_snapshot_check)
# Tests of atmosphere-demo's settings and keys; built only with the demo.
set(ATMOSPHERE_DEMO_TESTS test_demo_controls)

foreach(source ${ATMOSPHERE_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  list(FIND ATMOSPHERE_SCENE_TESTS ${name} scene_test)
  list(FIND ATMOSPHERE_DEMO_TESTS ${name} demo_test)
  if((scene_test GREATER -1 AND NOT TARGET atmosphere_render_support) OR
     (demo_test GREATER -1 AND NOT TARGET atmosphere_demo_controls))
    continue()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE atmosphere_test_support GTest::gtest_main)
  if(scene_test GREATER -1)
    target_link_libraries(${name} PRIVATE atmosphere_render_support)
  endif()
  if(demo_test GREATER -1)
    target_link_libraries(${name} PRIVATE atmosphere_demo_controls)
  endif()
  target_compile_definitions(${name} PRIVATE
    ATMOSPHERE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ATMOSPHERE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
    ATMOSPHERE_RENDER_EXE="$<$<TARGET_EXISTS:atmosphere-render>:$<TARGET_FILE:atmosphere-render>>"
    ATMOSPHERE_DEMO_EXE="$<$<TARGET_EXISTS:atmosphere-demo>:$<TARGET_FILE:atmosphere-demo>>"
    ATMOSPHERE_COMPARE_EXE="$<$<TARGET_EXISTS:atmosphere-compare>:$<TARGET_FILE:atmosphere-compare>>")
  if(TARGET atmosphere-render)
    add_dependencies(${name} atmosphere-render)
  endif()
  if(name MATCHES "^test_cli_(demo|output)$" AND TARGET atmosphere-demo)
    add_dependencies(${name} atmosphere-demo)
  endif()
  if(name STREQUAL "test_cli_output" AND TARGET atmosphere-compare)
    add_dependencies(${name} atmosphere-compare)
  endif()
  atmosphere_warnings(${name})
  set(labels "cpu")
  if(name MATCHES "^test_gpu_")
    set(labels "gpu")
  elseif(name MATCHES "^test_cli_")
    set(labels "cli")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}" TIMEOUT 600)
endforeach()

# test_image_io writes EXR files the library never writes (half, grey, unsigned
# int channels) to test the reader, so it uses OpenEXR directly.
if(TARGET test_image_io)
  target_link_libraries(test_image_io PRIVATE OpenEXR::OpenEXR)
endif()

# test_version compares version() and the header's macros with project(VERSION).
if(TARGET test_version)
  target_compile_definitions(test_version PRIVATE
    ATMOSPHERE_PROJECT_VERSION="${PROJECT_VERSION}"
    ATMOSPHERE_PROJECT_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
    ATMOSPHERE_PROJECT_VERSION_MINOR=${PROJECT_VERSION_MINOR}
    ATMOSPHERE_PROJECT_VERSION_PATCH=${PROJECT_VERSION_PATCH})
endif()

add_subdirectory(benchmarks)
add_subdirectory(fuzz)
add_subdirectory(package)
add_subdirectory(stress)

# Formatting is part of the tests where clang-format is installed.
find_program(CLANG_FORMAT_EXECUTABLE clang-format)
if(CLANG_FORMAT_EXECUTABLE)
  add_test(NAME clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh)
  set_tests_properties(clang_format PROPERTIES LABELS "format"
                       ENVIRONMENT "CLANG_FORMAT=${CLANG_FORMAT_EXECUTABLE}")
endif()
