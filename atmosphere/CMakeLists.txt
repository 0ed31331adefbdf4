# The library: physics, reference, tables and the GL renderer (which takes the
# caller's GL context and loader, so it links no GL library). The headless part
# (OSMesa context, image files) is a separate target so an engine does not pull in
# OSMesa.
include(GNUInstallDirs)
file(GLOB ATMOSPHERE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE ATMOSPHERE_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/gl/*.cpp)
file(GLOB ATMOSPHERE_HEADLESS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/headless/*.cpp)
# The public headers (installed to include/atmosphere/); those of the headless
# target are installed with it only.
file(GLOB ATMOSPHERE_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/atmosphere/*.h)
set(ATMOSPHERE_HEADLESS_HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include/atmosphere/headless.h
                                ${CMAKE_CURRENT_SOURCE_DIR}/include/atmosphere/image_io.h
                                ${CMAKE_CURRENT_SOURCE_DIR}/include/atmosphere/frame_timing.h)
list(REMOVE_ITEM ATMOSPHERE_PUBLIC_HEADERS ${ATMOSPHERE_HEADLESS_HEADERS})
# The data: spectral tables (CSV) and the measured quality table (JSON, written by
# `atmosphere-render bench --json`; quality_presets.h).
file(GLOB ATMOSPHERE_DATA_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/*.csv
     ${CMAKE_CURRENT_SOURCE_DIR}/data/*.json)
file(GLOB ATMOSPHERE_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/shared/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders/passes/*.glsl)

atmosphere_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp ${ATMOSPHERE_DATA_FILES})
atmosphere_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
                       ${ATMOSPHERE_SHADER_FILES} TABLE kShaderFiles)

# atmosphere/version.h: project(VERSION) as macros, generated into the build tree
# (and installed); src/version.cpp compiles the same numbers into the library.
set(ATMOSPHERE_GENERATED_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/include/atmosphere/version.h.in
               ${ATMOSPHERE_GENERATED_INCLUDE_DIR}/atmosphere/version.h @ONLY)
# For the install rules (cmake/Install.cmake) and the header tests (tests/package).
set(ATMOSPHERE_GENERATED_INCLUDE_DIR ${ATMOSPHERE_GENERATED_INCLUDE_DIR} PARENT_SCOPE)
set(ATMOSPHERE_PUBLIC_HEADERS ${ATMOSPHERE_PUBLIC_HEADERS} PARENT_SCOPE)
set(ATMOSPHERE_HEADLESS_HEADERS ${ATMOSPHERE_HEADLESS_HEADERS} PARENT_SCOPE)

add_library(atmosphere ${ATMOSPHERE_CORE_SOURCES} ${ATMOSPHERE_GL_SOURCES}
                       ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp
                       ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_library(atmosphere::atmosphere ALIAS atmosphere)
target_include_directories(atmosphere PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<BUILD_INTERFACE:${ATMOSPHERE_GENERATED_INCLUDE_DIR}>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
# glm and Threads are in the public interface (glm types in the headers; the
# reference's worker threads). nlohmann_json is header-only and used by the .cpp
# files only: BUILD_INTERFACE keeps it out of the exported link interface, so a
# consumer of the static library needs nothing for it.
# The public headers are C++17 (std::optional, std::variant, std::string_view):
# consumers get the requirement with the target.
target_compile_features(atmosphere PUBLIC cxx_std_17)
target_link_libraries(atmosphere PUBLIC glm::glm Threads::Threads
                                 PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# SOVERSION: the ABI may change with every minor version while the major is 0
# (libatmosphere.so.0.1), then with the major (libatmosphere.so.1). The same
# rule as the package's version check (SameMinorVersion for 0.x, cmake/Install.cmake).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(ATMOSPHERE_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(ATMOSPHERE_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(atmosphere PROPERTIES POSITION_INDEPENDENT_CODE ON
                                            VERSION ${PROJECT_VERSION}
                                            SOVERSION ${ATMOSPHERE_SOVERSION})
atmosphere_warnings(atmosphere)

if(NOT ATMOSPHERE_BUILD_HEADLESS)
  return()
endif()
add_library(atmosphere_headless ${ATMOSPHERE_HEADLESS_SOURCES})
add_library(atmosphere::headless ALIAS atmosphere_headless)
target_include_directories(atmosphere_headless PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(atmosphere_headless SYSTEM PRIVATE ${STB_INCLUDE_DIR})
# Private: its headers name no OSMesa or OpenEXR type. A static build's consumers
# still link them; the package config finds them for the headless component only.
target_link_libraries(atmosphere_headless PUBLIC atmosphere PRIVATE PkgConfig::OSMESA
                                                                     OpenEXR::OpenEXR)
set_target_properties(atmosphere_headless PROPERTIES EXPORT_NAME headless
                                                     POSITION_INDEPENDENT_CODE ON
                                                     VERSION ${PROJECT_VERSION}
                                                     SOVERSION ${ATMOSPHERE_SOVERSION})
atmosphere_warnings(atmosphere_headless)
