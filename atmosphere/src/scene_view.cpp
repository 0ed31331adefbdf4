#include "atmosphere/scene_view.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <sstream>

#include "atmosphere/envelope.h"

namespace atmosphere {

glm::dvec3 up_vector(UpAxis up) {
  return up == UpAxis::kPositiveZ ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(0.0, 1.0, 0.0);
}

glm::dvec3 camera_world_position(const SceneView& view) {
  return glm::dvec3(glm::inverse(view.view)[3]);
}

glm::dvec3 camera_planet_position(const SceneView& view, double bottom_radius_m) {
  if (view.planet_centre) {
    return (camera_world_position(view) - *view.planet_centre) * view.metres_per_unit;
  }
  return (bottom_radius_m + view.camera_altitude_m) * up_vector(view.up);
}

SceneView perspective_scene_view(const SkyView& view, DepthConvention depth, double near_m,
                                 double far_m) {
  const Camera& c = view.camera;
  const glm::dvec3 forward = direction_from_angles(c.pitch_rad, c.yaw_rad);
  const glm::dvec3 right(std::sin(c.yaw_rad), -std::cos(c.yaw_rad), 0.0);
  const glm::dvec3 up = glm::cross(right, forward);
  const glm::dvec3 eye(0.0, 0.0, view.altitude_m);
  SceneView scene;
  // World -> eye: the eye's x, y, -z axes are right, up, forward (column-major:
  // m[column][row]).
  const glm::dvec3 rows[3] = {right, up, -forward};
  scene.view = glm::dmat4(1.0);
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) scene.view[col][r] = rows[r][col];
    scene.view[3][r] = -glm::dot(rows[r], eye);
  }
  // camera.h's field of view is horizontal; the vertical follows from the
  // image's aspect ratio.
  const double tan_x = std::tan(0.5 * c.fov_rad);
  const double tan_y = tan_x * c.height / c.width;
  scene.projection = glm::dmat4(0.0);
  scene.projection[0][0] = 1.0 / tan_x;
  scene.projection[1][1] = 1.0 / tan_y;
  scene.projection[2][3] = -1.0;  // clip w = -z_eye
  if (depth == DepthConvention::kReversedZ) {
    scene.projection[3][2] = near_m;  // NDC z = near / -z_eye: 1 at the near plane, 0 at infinity
  } else {
    scene.projection[2][2] = -(far_m + near_m) / (far_m - near_m);
    scene.projection[3][2] = -2.0 * far_m * near_m / (far_m - near_m);
  }
  scene.depth = depth;
  scene.metres_per_unit = 1.0;
  scene.up = UpAxis::kPositiveZ;
  scene.camera_altitude_m = view.altitude_m;
  scene.sun_direction = sun_direction(view);
  return scene;
}

namespace {

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

}  // namespace

Status validate(const SceneView& view, double bottom_radius_m) {
  std::ostringstream error;
  if (!finite(view.view)) error << "view.view has a non-finite element\n";
  if (!finite(view.projection)) error << "view.projection has a non-finite element\n";
  // A perspective projection's last row is (0, 0, -1, 0): clip w = -z_eye.
  const glm::dmat4& p = view.projection;
  if (p[0][3] != 0.0 || p[1][3] != 0.0 || p[2][3] != -1.0 || p[3][3] != 0.0) {
    error << "view.projection is not an OpenGL perspective projection (its last row must be "
             "(0, 0, -1, 0); orthographic projections are not supported)\n";
  }
  if (!(view.metres_per_unit > 0.0) || !std::isfinite(view.metres_per_unit)) {
    error << "view.metres_per_unit = " << view.metres_per_unit << " must be finite and > 0\n";
  }
  const double sun = glm::length(view.sun_direction);
  if (!(std::abs(sun - 1.0) <= 1e-6)) {
    error << "view.sun_direction has length " << sun << "; it must be a unit vector\n";
  }
  if (view.planet_centre) {
    const glm::dvec3 c = *view.planet_centre;
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) {
      error << "view.planet_centre must be finite\n";
    } else if (finite(view.view)) {
      const double distance = glm::length(camera_planet_position(view, bottom_radius_m));
      if (distance < bottom_radius_m) {
        error << "view.planet_centre puts the camera below the ground (its distance from the "
                 "centre is less than the planet's radius, "
              << bottom_radius_m << " m)\n";
      } else if (distance - bottom_radius_m > envelope::kMaxCameraAltitudeM) {
        error << "view.planet_centre puts the camera " << distance - bottom_radius_m
              << " m above the ground; valid: at most " << envelope::kMaxCameraAltitudeM
              << " m (envelope.h)\n";
      }
    }
  } else if (!(view.camera_altitude_m >= envelope::kMinCameraAltitudeM &&
               view.camera_altitude_m <= envelope::kMaxCameraAltitudeM)) {
    error << "view.camera_altitude_m = " << view.camera_altitude_m << " is outside ["
          << envelope::kMinCameraAltitudeM << ", " << envelope::kMaxCameraAltitudeM
          << "] m (the ground to the envelope's highest camera, envelope.h)\n";
  }
  std::string text = error.str();
  if (text.empty()) return {};
  text.pop_back();
  return Error{text};
}

}  // namespace atmosphere
