cmake_minimum_required(VERSION 3.20)
project(atmosphere VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ATMOSPHERE_BUILD_TESTS "Build the tests and benchmarks" ON)
option(ATMOSPHERE_BUILD_DEMO "Build atmosphere-render and the demo" ON)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
# OpenEXR 3 (Debian's libopenexr-dev): the .exr files of the headless library.
find_package(OpenEXR 3.1 CONFIG REQUIRED)

include(cmake/Warnings.cmake)
include(cmake/EmbedFiles.cmake)

add_subdirectory(atmosphere)
if(ATMOSPHERE_BUILD_DEMO)
  add_subdirectory(demo)
endif()
if(ATMOSPHERE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
