# A minimal consumer of an installed atmosphere: only find_package(atmosphere).
# tests/package/install_and_build.sh builds it against a fresh install prefix.
#   -DCONSUMER_HEADLESS=ON  asks for the headless component too and links it.
cmake_minimum_required(VERSION 3.21)
project(atmosphere_consumer LANGUAGES CXX)

option(CONSUMER_HEADLESS "Use atmosphere::headless (find_package COMPONENTS headless)" OFF)

if(CONSUMER_HEADLESS)
  find_package(atmosphere 0.1 CONFIG REQUIRED COMPONENTS headless)
else()
  find_package(atmosphere 0.1 CONFIG REQUIRED)
  # Without the component, the package defines no headless target and searches
  # neither OSMesa nor OpenEXR.
  if(TARGET atmosphere::headless OR TARGET PkgConfig::OSMESA OR TARGET OpenEXR::OpenEXR)
    message(FATAL_ERROR "find_package(atmosphere) without COMPONENTS headless defined "
                        "atmosphere::headless or searched its dependencies")
  endif()
endif()
message(STATUS "atmosphere ${atmosphere_VERSION} from ${atmosphere_DIR}")

add_executable(atmosphere_consumer main.cpp)
# No CXX_STANDARD of its own: atmosphere::atmosphere requires C++17 (cxx_std_17).
target_compile_options(atmosphere_consumer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(atmosphere_consumer PRIVATE atmosphere::atmosphere)
if(CONSUMER_HEADLESS)
  target_link_libraries(atmosphere_consumer PRIVATE atmosphere::headless)
  target_compile_definitions(atmosphere_consumer PRIVATE CONSUMER_HEADLESS=1)
endif()
