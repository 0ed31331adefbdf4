#include "controls.h"

// GLFW without its GL header: the demo loads OpenGL through GLFW (engine_gl.h).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "atmosphere/quality_presets.h"
#include "atmosphere/units.h"

namespace atmosphere_demo {

namespace {

constexpr double kAngleStepDeg = 5.0;
constexpr double kFineAngleStepDeg = 1.0;
constexpr double kAltitudeStep = 2.0;
constexpr double kFineAltitudeStep = 1.25;
constexpr double kFogDensityStep = 1.5;
constexpr double kExposureStep = 1.25;

struct KeyBinding {
  int key;
  const char* help;  // its group in the help line ("" for a second key of a group)
  std::function<DemoAction(DemoSettings&, bool shift, int atmosphere_count)> act;
};

double angle_step(bool shift) { return shift ? kFineAngleStepDeg : kAngleStepDeg; }
double altitude_step(bool shift) { return shift ? kFineAltitudeStep : kAltitudeStep; }

const std::vector<KeyBinding>& bindings() {
  using S = DemoSettings;
  static const std::vector<KeyBinding> table = {
      {GLFW_KEY_LEFT, "arrows: sun",
       [](S& s, bool sh, int) {
         s.sun_azimuth_deg -= angle_step(sh);
         return DemoAction::kNone;
       }},
      {GLFW_KEY_RIGHT, "",
       [](S& s, bool sh, int) {
         s.sun_azimuth_deg += angle_step(sh);
         return DemoAction::kNone;
       }},
      {GLFW_KEY_UP, "",
       [](S& s, bool sh, int) {
         s.sun_elevation_deg += angle_step(sh);
         return DemoAction::kNone;
       }},
      {GLFW_KEY_DOWN, "",
       [](S& s, bool sh, int) {
         s.sun_elevation_deg -= angle_step(sh);
         return DemoAction::kNone;
       }},
      {GLFW_KEY_PAGE_UP, "PgUp/PgDn/Home: altitude",
       [](S& s, bool sh, int) {
         s.altitude_m *= altitude_step(sh);
         return DemoAction::kNone;
       }},
      {GLFW_KEY_PAGE_DOWN, "",
       [](S& s, bool sh, int) {
         s.altitude_m /= altitude_step(sh);
         return DemoAction::kNone;
       }},
      {GLFW_KEY_HOME, "",
       [](S& s, bool, int) {
         s.altitude_m = DemoSettings{}.altitude_m;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_F, "F: fog",
       [](S& s, bool sh, int) {
         s.fog = cycle(fog_choice_names(), s.fog, sh ? -1 : 1);
         return DemoAction::kNone;
       }},
      {GLFW_KEY_RIGHT_BRACKET, "[ ]: fog density",
       [](S& s, bool, int) {
         s.fog_density_scale *= kFogDensityStep;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_LEFT_BRACKET, "",
       [](S& s, bool, int) {
         s.fog_density_scale /= kFogDensityStep;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_EQUAL, "- =: exposure",
       [](S& s, bool, int) {
         s.exposure *= kExposureStep;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_KP_ADD, "",
       [](S& s, bool, int) {
         s.exposure *= kExposureStep;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_MINUS, "",
       [](S& s, bool, int) {
         s.exposure /= kExposureStep;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_KP_SUBTRACT, "",
       [](S& s, bool, int) {
         s.exposure /= kExposureStep;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_Q, "Q: quality",
       [](S& s, bool sh, int) {
         s.quality = cycle(atmosphere::quality_preset_names(), s.quality, sh ? -1 : 1);
         return DemoAction::kNone;
       }},
      {GLFW_KEY_M, "M: multiple scattering",
       [](S& s, bool, int) {
         s.multiple_scattering = !s.multiple_scattering;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_A, "A: atmosphere",
       [](S& s, bool sh, int count) {
         s.atmosphere = count > 0 ? (s.atmosphere + (sh ? count - 1 : 1)) % count : 0;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_H, "H: panel",
       [](S& s, bool, int) {
         s.ui = !s.ui;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_F1, "",
       [](S& s, bool, int) {
         s.ui = !s.ui;
         return DemoAction::kNone;
       }},
      {GLFW_KEY_F12, "F12/P: screenshot (Shift: with panel)",
       [](S&, bool sh, int) {
         return sh ? DemoAction::kScreenshotWithUi : DemoAction::kScreenshot;
       }},
      {GLFW_KEY_P, "",
       [](S&, bool sh, int) {
         return sh ? DemoAction::kScreenshotWithUi : DemoAction::kScreenshot;
       }},
      {GLFW_KEY_R, "R: reset", [](S&, bool, int) { return DemoAction::kReset; }},
      {GLFW_KEY_ESCAPE, "Esc: quit", [](S&, bool, int) { return DemoAction::kQuit; }},
  };
  return table;
}

}  // namespace

std::string cycle(const std::vector<std::string>& names, const std::string& current, int step) {
  if (names.empty()) return current;
  const auto it = std::find(names.begin(), names.end(), current);
  if (it == names.end()) return names.front();
  const int n = static_cast<int>(names.size());
  const int i = static_cast<int>(it - names.begin());
  return names[static_cast<size_t>(((i + step) % n + n) % n)];
}

DemoAction apply_key(int key, int mods, DemoSettings& settings, int atmosphere_count) {
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  for (const KeyBinding& b : bindings()) {
    if (b.key != key) continue;
    const DemoAction action = b.act(settings, shift, atmosphere_count);
    clamp_settings(settings, atmosphere_count);
    return action;
  }
  return DemoAction::kNone;
}

void apply_drag(double dx_px, double dy_px, int width, DemoSettings& settings) {
  if (width <= 0) return;
  // The angle of one pixel at the image's centre of a pinhole camera.
  const double focal_px = 0.5 * width / std::tan(0.5 * atmosphere::radians(settings.fov_deg));
  settings.yaw_deg += atmosphere::degrees(std::atan(dx_px / focal_px));
  settings.pitch_deg += atmosphere::degrees(std::atan(dy_px / focal_px));
  settings.yaw_deg = wrap_degrees(settings.yaw_deg);
  settings.pitch_deg = std::clamp(settings.pitch_deg, -kMaxPitchDeg, kMaxPitchDeg);
}

void apply_scroll(double steps, DemoSettings& settings) {
  settings.fov_deg = std::clamp(settings.fov_deg * std::pow(0.9, steps), kMinFovDeg, kMaxFovDeg);
}

std::string help_line() {
  std::string line = "drag: look | wheel: zoom";
  for (const KeyBinding& b : bindings()) {
    if (*b.help != '\0') line += std::string(" | ") + b.help;
  }
  return line;
}

}  // namespace atmosphere_demo
