# An engine that builds atmosphere from source inside its own build, by
# add_subdirectory (default) or FetchContent (-DCONSUMER_USE_FETCHCONTENT=ON),
# from ATMOSPHERE_SOURCE_DIR. Configuring it checks that atmosphere, as a
# subproject, creates its library targets and nothing else (no tools, demo,
# tests, install rules) unless asked. tests/package/package_test.sh configures it
# (configure only: building would compile the library again).
cmake_minimum_required(VERSION 3.21)
project(atmosphere_subdirectory_consumer LANGUAGES CXX)

option(CONSUMER_USE_FETCHCONTENT "FetchContent instead of add_subdirectory" OFF)
if(NOT IS_DIRECTORY "${ATMOSPHERE_SOURCE_DIR}")
  message(FATAL_ERROR "set ATMOSPHERE_SOURCE_DIR to atmosphere's source directory")
endif()

if(CONSUMER_USE_FETCHCONTENT)
  include(FetchContent)
  # An engine would give GIT_REPOSITORY and GIT_TAG; SOURCE_DIR uses a local copy.
  FetchContent_Declare(atmosphere SOURCE_DIR "${ATMOSPHERE_SOURCE_DIR}")
  FetchContent_MakeAvailable(atmosphere)
else()
  add_subdirectory("${ATMOSPHERE_SOURCE_DIR}" atmosphere)
endif()

add_executable(engine engine.cpp)
target_link_libraries(engine PRIVATE atmosphere::atmosphere)

# Every target that atmosphere's directories define.
function(collect_targets directory out)
  get_property(targets DIRECTORY "${directory}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirectories DIRECTORY "${directory}" PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    collect_targets("${subdirectory}" more)
    list(APPEND targets ${more})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
if(CONSUMER_USE_FETCHCONTENT)
  set(atmosphere_directory "${atmosphere_SOURCE_DIR}")
else()
  set(atmosphere_directory "${ATMOSPHERE_SOURCE_DIR}")
endif()
collect_targets("${atmosphere_directory}" atmosphere_targets)
set(expected atmosphere)
if(ATMOSPHERE_BUILD_HEADLESS)
  list(APPEND expected atmosphere_headless)
endif()
list(SORT atmosphere_targets)
list(SORT expected)
if(NOT atmosphere_targets STREQUAL expected)
  message(FATAL_ERROR "atmosphere as a subproject defines the targets '${atmosphere_targets}', "
                      "expected only '${expected}'")
endif()
foreach(option ATMOSPHERE_BUILD_TESTS ATMOSPHERE_BUILD_DEMO ATMOSPHERE_INSTALL)
  if(${option})
    message(FATAL_ERROR "${option} is ON by default in a subproject")
  endif()
endforeach()
# Neither the tools' nor the tests' packages were searched, nor OSMesa without the
# headless target.
foreach(package GTest benchmark CLI11 glfw3)
  if(DEFINED ${package}_DIR OR ${package}_FOUND)
    message(FATAL_ERROR "atmosphere as a subproject searched ${package}")
  endif()
endforeach()
if(NOT ATMOSPHERE_BUILD_HEADLESS AND (DEFINED OSMESA_FOUND OR DEFINED OpenEXR_DIR))
  message(FATAL_ERROR "ATMOSPHERE_BUILD_HEADLESS=OFF, yet OSMesa or OpenEXR was searched")
endif()
message(STATUS "atmosphere as a subproject: targets ${atmosphere_targets}")
