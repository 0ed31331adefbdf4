#include "engine_camera.h"

#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

namespace example_engine {

glm::dvec3 direction_from_angles(double azimuth_rad, double elevation_rad) {
  return {std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad),
          -std::cos(elevation_rad) * std::cos(azimuth_rad)};
}

glm::dmat4 view_matrix(const EngineCamera& camera) {
  const glm::dvec3 forward = direction_from_angles(camera.yaw_rad, camera.pitch_rad);
  return glm::lookAt(camera.position, camera.position + forward, glm::dvec3(0.0, 1.0, 0.0));
}

glm::dmat4 projection_matrix(const EngineCamera& camera, bool reversed_z) {
  if (!reversed_z) {
    return glm::perspective(camera.fov_y_rad, camera.aspect, camera.near_m, camera.far_m);
  }
  const double f = 1.0 / std::tan(0.5 * camera.fov_y_rad);
  glm::dmat4 p(0.0);  // p[column][row]
  p[0][0] = f / camera.aspect;
  p[1][1] = f;
  p[2][3] = -1.0;           // w_clip = -z_eye, the distance in front of the eye
  p[3][2] = camera.near_m;  // z_clip = near: z_ndc = near / -z_eye
  return p;
}

}  // namespace example_engine
