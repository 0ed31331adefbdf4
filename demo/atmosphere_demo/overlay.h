// The demo's panel (Dear ImGui, its GLFW and OpenGL 3 backends): sliders and
// menus for every setting, the frame time, the renderer's per-frame report
// (what it rebuilt and what it skipped) and the help line along the bottom.
// ImGui's backends install their GLFW callbacks after the demo's own and call
// them in turn, so the demo's keys and mouse keep working; wants_keyboard() and
// wants_mouse() say when the panel has the input.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "atmosphere/result.h"
#include "controls.h"
#include "demo_frame.h"
#include "demo_settings.h"

struct GLFWwindow;

namespace atmosphere_demo {

// What the panel shows besides the settings.
struct OverlayStatus {
  double frame_ms = 0.0;           // the last frame's wall time, ms
  double smoothed_frame_ms = 0.0;  // its moving average over about half a second
  long long frame = 0;             // frames drawn so far
  std::string gl;                  // the context's GL_VERSION and GL_RENDERER
  std::string rebuilt;             // what this frame rebuilt, one line
  std::string last_rebuild;        // the last frame that rebuilt anything, and what
  const atmosphere_render::DemoFrameReport* report = nullptr;
  std::string message;  // the last screenshot written, or an error
};

class Overlay {
 public:
  // ImGui's context and backends for `window`, whose context is current.
  static atmosphere::Result<Overlay> create(GLFWwindow* window);
  Overlay(Overlay&& other) noexcept;
  Overlay& operator=(Overlay&&) = delete;
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;
  ~Overlay();

  // Builds this frame's panel over `settings` (changed in place by its widgets)
  // and draws it into the bound default framebuffer; a button's action is
  // returned.
  DemoAction draw(DemoSettings& settings, const std::vector<AtmosphereEntry>& atmospheres,
                  const OverlayStatus& status);

  bool wants_keyboard() const;
  bool wants_mouse() const;

 private:
  Overlay() = default;
  bool live_ = false;
};

}  // namespace atmosphere_demo
