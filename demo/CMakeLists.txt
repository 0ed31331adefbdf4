find_package(CLI11 REQUIRED)
file(GLOB ATMOSPHERE_RENDER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/*.cpp)
add_executable(atmosphere-render ${ATMOSPHERE_RENDER_SOURCES})
target_link_libraries(atmosphere-render PRIVATE atmosphere::atmosphere atmosphere::headless
                                                CLI11::CLI11 nlohmann_json::nlohmann_json)
atmosphere_warnings(atmosphere-render)

# atmosphere-compare: the GPU-vs-reference table at any size.
add_executable(atmosphere-compare ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_compare/main.cpp)
target_link_libraries(atmosphere-compare PRIVATE atmosphere::atmosphere atmosphere::headless
                                                 CLI11::CLI11)
atmosphere_warnings(atmosphere-compare)
