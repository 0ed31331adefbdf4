find_package(CLI11 REQUIRED)

# The parts of atmosphere-render the tests link directly: the demo scene and its
# camera (`render --scene demo`; the tests see exactly the geometry and matrices
# the tool renders) and the snapshot check (`compare`, `sweep --check`).
set(ATMOSPHERE_RENDER_SUPPORT_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/demo_scene.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/scene_camera.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/snapshot_check.cpp)
add_library(atmosphere_render_support STATIC ${ATMOSPHERE_RENDER_SUPPORT_SOURCES})
target_include_directories(atmosphere_render_support PUBLIC
                           ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render)
target_link_libraries(atmosphere_render_support PUBLIC atmosphere::atmosphere
                                                       atmosphere::headless
                                                       nlohmann_json::nlohmann_json)
atmosphere_warnings(atmosphere_render_support)

file(GLOB ATMOSPHERE_RENDER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/*.cpp)
list(REMOVE_ITEM ATMOSPHERE_RENDER_SOURCES ${ATMOSPHERE_RENDER_SUPPORT_SOURCES})
add_executable(atmosphere-render ${ATMOSPHERE_RENDER_SOURCES})
target_link_libraries(atmosphere-render PRIVATE atmosphere_render_support atmosphere::atmosphere
                                                atmosphere::headless CLI11::CLI11
                                                nlohmann_json::nlohmann_json)
atmosphere_warnings(atmosphere-render)

# atmosphere-compare: the GPU-vs-reference table at any size.
add_executable(atmosphere-compare ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_compare/main.cpp)
target_link_libraries(atmosphere-compare PRIVATE atmosphere::atmosphere atmosphere::headless
                                                 CLI11::CLI11)
atmosphere_warnings(atmosphere-compare)
