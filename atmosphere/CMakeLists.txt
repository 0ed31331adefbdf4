# The library: physics, reference, tables and the GL renderer (which takes the
# caller's GL context and loader, so it links no GL library). The headless part
# (OSMesa context, image files) is a separate target so an engine does not pull in
# OSMesa.
file(GLOB ATMOSPHERE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE ATMOSPHERE_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/gl/*.cpp)
file(GLOB ATMOSPHERE_HEADLESS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/headless/*.cpp)
# The data: spectral tables (CSV) and the measured quality table (JSON, written by
# `atmosphere-render bench --json`; quality_presets.h).
file(GLOB ATMOSPHERE_DATA_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/*.csv
     ${CMAKE_CURRENT_SOURCE_DIR}/data/*.json)
file(GLOB ATMOSPHERE_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/shared/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders/passes/*.glsl)

atmosphere_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp ${ATMOSPHERE_DATA_FILES})
atmosphere_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
                       ${ATMOSPHERE_SHADER_FILES} TABLE kShaderFiles)

add_library(atmosphere ${ATMOSPHERE_CORE_SOURCES} ${ATMOSPHERE_GL_SOURCES}
                       ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp
                       ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_library(atmosphere::atmosphere ALIAS atmosphere)
target_include_directories(atmosphere PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(atmosphere PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(atmosphere PUBLIC Threads::Threads)
set_target_properties(atmosphere PROPERTIES POSITION_INDEPENDENT_CODE ON)
atmosphere_warnings(atmosphere)

add_library(atmosphere_headless ${ATMOSPHERE_HEADLESS_SOURCES})
add_library(atmosphere::headless ALIAS atmosphere_headless)
target_include_directories(atmosphere_headless PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(atmosphere_headless SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(atmosphere_headless PUBLIC atmosphere PRIVATE PkgConfig::OSMESA
                                                                     OpenEXR::OpenEXR)
atmosphere_warnings(atmosphere_headless)
