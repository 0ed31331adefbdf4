#include "controls.h"

#include <algorithm>
#include <cmath>

namespace example_engine {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr double kTurnDegPerS = 30.0;
constexpr double kWalkMPerS = 300.0;
constexpr double kClimbMPerS = 200.0;
constexpr double kSunDegPerS = 5.0;

bool held(GLFWwindow* window, int key) { return glfwGetKey(window, key) == GLFW_PRESS; }

// +1 while `up` is held, -1 while `down` is, else 0.
double axis(GLFWwindow* window, int up, int down) {
  return (held(window, up) ? 1.0 : 0.0) - (held(window, down) ? 1.0 : 0.0);
}

}  // namespace

bool apply_keys(GLFWwindow* window, double seconds, double (*ground_m)(double, double, double),
                double planet_radius_m, ViewState& state) {
  if (held(window, GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, GLFW_TRUE);
  EngineCamera& camera = state.camera;
  const double turn = axis(window, GLFW_KEY_RIGHT, GLFW_KEY_LEFT);
  const double look = axis(window, GLFW_KEY_UP, GLFW_KEY_DOWN);
  const double walk = axis(window, GLFW_KEY_W, GLFW_KEY_S);
  const double climb = axis(window, GLFW_KEY_PAGE_UP, GLFW_KEY_PAGE_DOWN);
  const double sun = axis(window, GLFW_KEY_RIGHT_BRACKET, GLFW_KEY_LEFT_BRACKET);
  if (turn == 0.0 && look == 0.0 && walk == 0.0 && climb == 0.0 && sun == 0.0) return false;

  camera.yaw_rad += turn * kTurnDegPerS * kDegree * seconds;
  camera.pitch_rad =
      std::clamp(camera.pitch_rad + look * kTurnDegPerS * kDegree * seconds, -1.4, 1.4);
  camera.position.x += walk * kWalkMPerS * seconds * std::sin(camera.yaw_rad);
  camera.position.z -= walk * kWalkMPerS * seconds * std::cos(camera.yaw_rad);
  camera.position.y += climb * kClimbMPerS * seconds;
  const double floor_m = ground_m(camera.position.x, camera.position.z, planet_radius_m) + 2.0;
  camera.position.y = std::clamp(camera.position.y, floor_m, 20000.0);
  state.sun_elevation_deg =
      std::clamp(state.sun_elevation_deg + sun * kSunDegPerS * seconds, -10.0, 90.0);
  return true;
}

}  // namespace example_engine
