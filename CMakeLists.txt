# 3.21 for PROJECT_IS_TOP_LEVEL (Debian 12 has 3.25).
cmake_minimum_required(VERSION 3.21)
project(atmosphere VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The tools, the demo, the tests and the install rules are on by default only
# when atmosphere is the top-level project: an engine that add_subdirectory()s or
# FetchContent()s it gets the two library targets and nothing else unless it asks.
option(ATMOSPHERE_BUILD_TESTS "Build the tests and benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(ATMOSPHERE_BUILD_DEMO "Build atmosphere-render, atmosphere-compare and the demo"
       ${PROJECT_IS_TOP_LEVEL})
option(ATMOSPHERE_INSTALL "Generate the install rules (headers, libraries, CMake package, pkg-config)"
       ${PROJECT_IS_TOP_LEVEL})
# atmosphere::headless (OSMesa, OpenEXR). Without it, neither OSMesa nor OpenEXR
# is searched; the tools and the tests need it.
option(ATMOSPHERE_BUILD_HEADLESS "Build atmosphere::headless (OSMesa context, image files)" ON)
if((ATMOSPHERE_BUILD_TESTS OR ATMOSPHERE_BUILD_DEMO) AND NOT ATMOSPHERE_BUILD_HEADLESS)
  message(FATAL_ERROR "ATMOSPHERE_BUILD_TESTS and ATMOSPHERE_BUILD_DEMO need "
                      "ATMOSPHERE_BUILD_HEADLESS=ON (they render with OSMesa)")
endif()

# What the library itself needs; the tools' and tests' own packages are searched
# in demo/ and tests/, only when those are built.
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
if(ATMOSPHERE_BUILD_HEADLESS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
  # OpenEXR 3 (Debian's libopenexr-dev): the .exr files of the headless library.
  find_package(OpenEXR 3.1 CONFIG REQUIRED)
endif()

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/EmbedFiles.cmake)

add_subdirectory(atmosphere)
if(ATMOSPHERE_INSTALL)
  include(cmake/Install.cmake)
endif()
if(ATMOSPHERE_BUILD_DEMO)
  add_subdirectory(demo)
endif()
if(ATMOSPHERE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
