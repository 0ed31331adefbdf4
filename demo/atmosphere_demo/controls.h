// The demo's keys and mouse: one table of key bindings that both acts on the
// settings and writes the help line, so that the two cannot disagree.
//   drag (left button): turn the view; wheel: field of view
//   Left/Right: sun azimuth; Up/Down: sun elevation (Shift: finer steps)
//   PageUp/PageDown: altitude x2 / /2 (Shift: x1.25); Home: back to the ground
//   F (Shift+F): next (previous) fog; [ and ]: fog density /1.5, x1.5
//   - and = (keypad - and +): exposure /1.25, x1.25
//   Q: next quality preset; M: multiple scattering on/off; A: next atmosphere
//   H or F1: panel and overlay on/off; F12 or P: screenshot (Shift: with the
//   panel); R: reset to the start; Esc: quit
#pragma once

#include <string>

#include "demo_settings.h"

namespace atmosphere_demo {

// What a key asks of the application, beyond a change of the settings.
enum class DemoAction {
  kNone,
  kScreenshot,        // the frame, without the panel
  kScreenshotWithUi,  // the window as shown, panel included
  kReset,             // the settings the demo started with
  kQuit,
};

// Applies a key press (GLFW key code and modifier bits) to `settings`, kept
// within their ranges; unknown keys change nothing.
DemoAction apply_key(int key, int mods, DemoSettings& settings, int atmosphere_count);

// A drag of the mouse by (dx, dy) pixels over a frame `width` pixels wide: the
// scene follows the pointer (a drag to the right turns the view left), one
// pixel being one pixel's angle at the centre.
void apply_drag(double dx_px, double dy_px, int width, DemoSettings& settings);
// The wheel: each step up narrows the field of view by 10%.
void apply_scroll(double steps, DemoSettings& settings);

// One line listing the keys, e.g. "drag: look | wheel: zoom | arrows: sun | ...".
std::string help_line();

// The choice after (or before, for step -1) `current` in `names`, cyclically;
// the first when `current` is not among them.
std::string cycle(const std::vector<std::string>& names, const std::string& current, int step);

}  // namespace atmosphere_demo
