#include "scene_camera.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace atmosphere_render {

glm::dvec3 camera_world_position(const atmosphere::SkyView& view) {
  return {0.0, 0.0, view.altitude_m};
}

atmosphere::SceneView perspective_scene_view(const atmosphere::SkyView& view,
                                             atmosphere::DepthConvention depth) {
  const atmosphere::Camera& c = view.camera;
  const glm::dvec3 forward = atmosphere::direction_from_angles(c.pitch_rad, c.yaw_rad);
  const glm::dvec3 right(std::sin(c.yaw_rad), -std::cos(c.yaw_rad), 0.0);
  const glm::dvec3 up = glm::cross(right, forward);
  const glm::dvec3 eye = camera_world_position(view);

  atmosphere::SceneView scene;
  // World -> eye: the eye's x, y, -z axes are right, up, forward (column-major:
  // m[column][row]).
  const glm::dvec3 rows[3] = {right, up, -forward};
  scene.view = glm::dmat4(1.0);
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) scene.view[col][r] = rows[r][col];
    scene.view[3][r] = -glm::dot(rows[r], eye);
  }

  // camera.h's fov is horizontal; the image's vertical extent follows from its
  // aspect ratio.
  const double tan_x = std::tan(0.5 * c.fov_rad);
  const double tan_y = tan_x * c.height / c.width;
  scene.projection = glm::dmat4(0.0);
  scene.projection[0][0] = 1.0 / tan_x;
  scene.projection[1][1] = 1.0 / tan_y;
  scene.projection[2][3] = -1.0;  // clip w = -z_eye
  if (depth == atmosphere::DepthConvention::kReversedZ) {
    // NDC z = near / -z_eye: 1 at the near plane, 0 at infinity.
    scene.projection[3][2] = kNearPlaneM;
  } else {
    scene.projection[2][2] = -(kFarPlaneM + kNearPlaneM) / (kFarPlaneM - kNearPlaneM);
    scene.projection[3][2] = -2.0 * kFarPlaneM * kNearPlaneM / (kFarPlaneM - kNearPlaneM);
  }
  scene.depth = depth;
  scene.metres_per_unit = 1.0;
  scene.up = atmosphere::UpAxis::kPositiveZ;
  scene.camera_altitude_m = view.altitude_m;
  scene.sun_direction = atmosphere::sun_direction(view);
  return scene;
}

}  // namespace atmosphere_render
