find_package(CLI11 REQUIRED)

# What the tools share, and their tests see: the demo scene and its camera (so
# that the tests know the exact geometry and matrices the tools render), the
# tools' own GL objects (engine_gl), one frame of the scene as an engine draws it
# (demo_frame: `render --scene demo`, `bench`, atmosphere-demo's window), the
# command-line helpers (cli_common) and the snapshot check (snapshot_check:
# `compare`, `sweep --check`).
set(ATMOSPHERE_RENDER_SUPPORT_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/demo_scene.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/scene_camera.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/engine_gl.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/demo_frame.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/cli_common.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/stdout_check.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render/snapshot_check.cpp)
add_library(atmosphere_render_support STATIC ${ATMOSPHERE_RENDER_SUPPORT_SOURCES})
target_include_directories(atmosphere_render_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_render)
target_link_libraries(atmosphere_render_support PUBLIC atmosphere::atmosphere atmosphere::headless
                                                       nlohmann_json::nlohmann_json
                                                PRIVATE CLI11::CLI11)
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
target_link_libraries(atmosphere-compare PRIVATE atmosphere_render_support atmosphere::atmosphere
                                                 atmosphere::headless CLI11::CLI11)
atmosphere_warnings(atmosphere-compare)

# atmosphere-demo: the interactive window (GLFW 3.3, Dear ImGui's GLFW and
# OpenGL 3 backends from Debian's static libimgui.a, whose OpenGL 3 backend
# loads libGL itself with dlopen). Optional: without GLFW or Dear ImGui the rest
# builds.
find_package(glfw3 3.3 QUIET)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
if(glfw3_FOUND AND IMGUI_FOUND)
  # The fog menu is presets/fog/*.json, embedded so that the demo runs anywhere.
  file(GLOB ATMOSPHERE_DEMO_FOG_PRESETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/presets/fog/*.json)
  atmosphere_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_fog_presets.cpp
                         ${ATMOSPHERE_DEMO_FOG_PRESETS} TABLE kFogPresets)
  # The settings and the key table, without a window: what tests/test_demo_controls.cpp sees.
  set(ATMOSPHERE_DEMO_CONTROLS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_demo/demo_settings.cpp
                                       ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_demo/controls.cpp)
  add_library(atmosphere_demo_controls STATIC ${ATMOSPHERE_DEMO_CONTROLS_SOURCES}
                                              ${CMAKE_CURRENT_BINARY_DIR}/embedded_fog_presets.cpp)
  target_include_directories(atmosphere_demo_controls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_demo)
  # GLFW for its key codes (glfw3.h) only.
  target_link_libraries(atmosphere_demo_controls PUBLIC atmosphere_render_support atmosphere::atmosphere
                                                        glfw)
  atmosphere_warnings(atmosphere_demo_controls)

  file(GLOB ATMOSPHERE_DEMO_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_demo/*.cpp)
  list(REMOVE_ITEM ATMOSPHERE_DEMO_SOURCES ${ATMOSPHERE_DEMO_CONTROLS_SOURCES})
  add_executable(atmosphere-demo ${ATMOSPHERE_DEMO_SOURCES})
  target_link_libraries(atmosphere-demo PRIVATE atmosphere_demo_controls atmosphere_render_support
                                                atmosphere::atmosphere atmosphere::headless glfw
                                                PkgConfig::IMGUI CLI11::CLI11 ${CMAKE_DL_LIBS})
  atmosphere_warnings(atmosphere-demo)
else()
  message(STATUS "atmosphere-demo is not built: it needs GLFW 3.3 (libglfw3-dev) and Dear ImGui "
                 "(libimgui-dev)")
endif()
