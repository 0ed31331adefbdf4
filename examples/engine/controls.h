// The window's keys: the camera and the sun move, so that the module's work
// per change shows in its reports (a turn or a step rebuilds the
// aerial-perspective volume; a climb or a sun change, the sky-view table too).
//   left/right: turn   up/down: look up/down   W/S: walk forward/back
//   page up/down: climb/descend   [ ]: lower/raise the sun   Esc: quit
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "engine_camera.h"

namespace example_engine {

struct ViewState {
  EngineCamera camera;
  double sun_elevation_deg = 20.0;
  double sun_azimuth_deg = 135.0;  // from the camera's initial heading
};

// Applies the keys held during the last `seconds`; true if anything moved.
// `ground_m(x, z)` keeps the camera above the terrain.
bool apply_keys(GLFWwindow* window, double seconds, double (*ground_m)(double, double, double),
                double planet_radius_m, ViewState& state);

}  // namespace example_engine
