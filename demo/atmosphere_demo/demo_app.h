// The window loop of atmosphere-demo: each frame polls the keys and the mouse,
// hands what changed to the renderer (set_atmosphere, set_quality, set_colour:
// it rebuilds only what depends on a change), draws the demo scene as an engine
// draws it (demo_frame.h: geometry, sky, aerial perspective and fog into the
// demo's float framebuffer), shows it tone-mapped (display_pass.h), then the
// panel (overlay.h), and swaps. A scripted run (--frames N) stops after N
// frames and writes the last one (--screenshot).
#pragma once

#include <string>
#include <vector>

#include "demo_settings.h"

namespace atmosphere_demo {

struct DemoRun {
  DemoSettings settings;
  std::vector<AtmosphereEntry> atmospheres;  // at least one
  int width = 1280;                          // the window, screen coordinates
  int height = 720;
  long long frames = 0;  // > 0: a scripted run of that many frames; 0: until closed
  // The scripted run's output (written after the last frame), or the file the
  // screenshot key writes (default: the next free atmosphere-demo-NNN.png).
  std::string screenshot;
  bool screenshot_ui = false;  // the scripted screenshot is the window, panel included
  bool vsync = true;
};

// Runs the window; the exit code (0, or 1 after a message on stderr when the
// window, the GL context or a frame fails).
int run_demo(const DemoRun& run);

}  // namespace atmosphere_demo
