#include "view_uniforms.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace atmosphere {
namespace {

glm::vec4 row(const glm::dvec3& v, double w = 0.0) {
  return glm::vec4(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z),
                   static_cast<float>(w));
}

// The fields every view has.
shader::ViewParameters base(const ViewportRect& viewport) {
  shader::ViewParameters v{};
  v.clip_to_view = glm::mat4(1.0f);
  v.view_to_world = glm::mat4(1.0f);
  v.viewport = glm::vec4(static_cast<float>(viewport.x), static_cast<float>(viewport.y),
                         static_cast<float>(viewport.width), static_cast<float>(viewport.height));
  v.metres_per_unit = 1.0f;
  v.near_depth = -1.0f;
  v.far_depth = 1.0f;
  v.aerial_perspective = 1;
  return v;
}

}  // namespace

shader::ViewParameters make_view_parameters(double bottom_radius_m, const SkyView& view,
                                            const ViewportRect& viewport) {
  shader::ViewParameters v = base(viewport);
  const Camera& c = view.camera;
  switch (c.model) {
    case CameraModel::kPerspective:
      v.camera_model = shader::kCameraPerspective;
      break;
    case CameraModel::kFisheye:
      v.camera_model = shader::kCameraFisheye;
      break;
    case CameraModel::kEquirect:
      v.camera_model = shader::kCameraEquirect;
      break;
    case CameraModel::kCubemap:
      v.camera_model = shader::kCameraCubemap;
      break;
  }
  // The perspective frame, as camera.cpp builds it (in double, then rounded).
  const glm::dvec3 right(std::sin(c.yaw_rad), -std::cos(c.yaw_rad), 0.0);
  const glm::dvec3 forward = camera_forward(c);
  v.forward = row(forward);
  v.right = row(right);
  v.up = row(glm::cross(right, direction_from_angles(c.pitch_rad, c.yaw_rad)));
  v.image = glm::vec4(static_cast<float>(c.width), static_cast<float>(c.height),
                      static_cast<float>(std::tan(0.5 * c.fov_rad)), static_cast<float>(c.yaw_rad));
  v.camera = row(camera_position(bottom_radius_m, view), view.altitude_m);
  v.sun_direction = row(sun_direction(view));
  return v;
}

shader::ViewParameters make_view_parameters(double bottom_radius_m, const SceneView& view,
                                            const ViewportRect& viewport) {
  shader::ViewParameters v = base(viewport);
  v.camera_model = shader::kCameraMatrices;
  const glm::dmat4 view_to_world = glm::inverse(view.view);
  v.clip_to_view = glm::mat4(glm::inverse(view.projection));
  v.view_to_world = glm::mat4(view_to_world);
  // The eye looks down its -z axis.
  v.forward = row(glm::normalize(-glm::dvec3(view_to_world[2])));
  v.image = glm::vec4(static_cast<float>(viewport.width), static_cast<float>(viewport.height), 0.0f,
                      0.0f);
  const glm::dvec3 position = camera_planet_position(view, bottom_radius_m);
  const double altitude =
      view.planet_centre ? glm::length(position) - bottom_radius_m : view.camera_altitude_m;
  v.camera = row(position, altitude);
  v.sun_direction = row(view.sun_direction);
  v.metres_per_unit = static_cast<float>(view.metres_per_unit);
  if (view.depth == DepthConvention::kReversedZ) {
    v.near_depth = 1.0f;
    v.far_depth = 0.0f;
  }
  return v;
}

}  // namespace atmosphere
