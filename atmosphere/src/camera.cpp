#include "atmosphere/camera.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "atmosphere/environment_map.h"
#include "atmosphere/units.h"

namespace atmosphere {

glm::dvec3 direction_from_angles(double elevation_rad, double azimuth_rad) {
  const double c = std::cos(elevation_rad);
  return {c * std::cos(azimuth_rad), c * std::sin(azimuth_rad), std::sin(elevation_rad)};
}

glm::dvec3 camera_position(double bottom_radius_m, const SkyView& view) {
  return {0.0, 0.0, bottom_radius_m + view.altitude_m};
}

glm::dvec3 sun_direction(const SkyView& view) {
  return direction_from_angles(view.sun_elevation_rad, view.sun_azimuth_rad);
}

glm::dvec3 camera_forward(const Camera& camera) {
  switch (camera.model) {
    case CameraModel::kPerspective:
      return direction_from_angles(camera.pitch_rad, camera.yaw_rad);
    case CameraModel::kFisheye:
      return {0.0, 0.0, 1.0};
    case CameraModel::kEquirect:
      return direction_from_angles(0.0, camera.yaw_rad);
    case CameraModel::kCubemap:
      return cube_axes_to_world(glm::dvec3(0.0, 0.0, 1.0));
  }
  return {0.0, 0.0, 1.0};
}

std::optional<glm::dvec3> view_direction(const Camera& camera, double x, double y) {
  const double w = camera.width;
  const double h = camera.height;
  switch (camera.model) {
    case CameraModel::kPerspective: {
      const glm::dvec3 forward = direction_from_angles(camera.pitch_rad, camera.yaw_rad);
      // Right of the view's azimuth, taken from the yaw so that looking straight up
      // or down is still well defined.
      const glm::dvec3 right(std::sin(camera.yaw_rad), -std::cos(camera.yaw_rad), 0.0);
      const glm::dvec3 up = glm::cross(right, forward);
      const double tan_half = std::tan(0.5 * camera.fov_rad);
      const double sx = (2.0 * x / w - 1.0) * tan_half;
      const double sy = (1.0 - 2.0 * y / h) * tan_half * h / w;
      return glm::normalize(forward + sx * right + sy * up);
    }
    case CameraModel::kFisheye: {
      const double radius = 0.5 * std::min(w, h);
      const double dx = (x - 0.5 * w) / radius;
      const double dy = (y - 0.5 * h) / radius;
      const double rho = std::sqrt(dx * dx + dy * dy);
      if (rho > 1.0) return std::nullopt;
      const double zenith_angle = rho * 0.5 * kPi;
      return direction_from_angles(0.5 * kPi - zenith_angle, std::atan2(-dx, -dy));
    }
    case CameraModel::kEquirect: {
      const double azimuth = camera.yaw_rad + kPi - 2.0 * kPi * x / w;
      const double elevation = 0.5 * kPi - kPi * y / h;
      return direction_from_angles(elevation, azimuth);
    }
    case CameraModel::kCubemap: {
      const double n = w / 4.0;
      const double column = std::floor(x / n);
      const double row = std::floor(y / n);
      const int face = cross_face(static_cast<int>(column), static_cast<int>(row));
      if (face < 0) return std::nullopt;
      return cube_direction(face, (x - column * n) / n, (y - row * n) / n);
    }
  }
  return std::nullopt;
}

}  // namespace atmosphere
