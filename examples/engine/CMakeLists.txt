# The example engine: a standalone project that uses the atmosphere module as
# an installed package, as an engine would:
#
#   cmake -S examples/engine -B build-engine -DCMAKE_PREFIX_PATH=/where/atmosphere/is/installed
#   cmake --build build-engine
#   build-engine/atmosphere-example-engine --help
#
# It needs nothing from the atmosphere source tree.
cmake_minimum_required(VERSION 3.20)
project(atmosphere_example_engine LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# atmosphere::atmosphere: the renderer and the physics. atmosphere::headless:
# the OSMesa context of --headless and the PNG writer; an engine that never
# renders offscreen leaves it out and does not link OSMesa.
find_package(atmosphere 0.1 CONFIG REQUIRED COMPONENTS headless)
find_package(glfw3 3.3 REQUIRED)
find_package(glm CONFIG REQUIRED)
# The engine's GL types and enums come from Khronos' core-profile header; it
# links no GL library (every entry point comes through getProcAddress).
find_path(EXAMPLE_ENGINE_GLCOREARB_DIR GL/glcorearb.h REQUIRED)

add_executable(atmosphere-example-engine
  main.cpp
  options.cpp
  controls.cpp
  gl_functions.cpp
  gl_objects.cpp
  engine_camera.cpp
  scene.cpp
  frame.cpp
  frame_probes.cpp)
target_include_directories(atmosphere-example-engine SYSTEM PRIVATE
                           ${EXAMPLE_ENGINE_GLCOREARB_DIR})
target_link_libraries(atmosphere-example-engine PRIVATE atmosphere::atmosphere
                      atmosphere::headless glfw glm::glm)
option(EXAMPLE_ENGINE_WERROR "Treat the example's warnings as errors" ON)
target_compile_options(atmosphere-example-engine PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                       -Wconversion -Wno-sign-conversion
                       $<$<BOOL:${EXAMPLE_ENGINE_WERROR}>:-Werror>)
install(TARGETS atmosphere-example-engine)
