// Cameras and the view of a sky. World frame at the camera: +z is the local
// zenith, azimuth is measured in the horizontal plane from +x toward +y, and
// elevation from the horizon upward. The camera stands at `altitude_m` above the
// ground on the planet's +z axis, so its planet-centred position is
// (0, 0, bottom_radius + altitude).
#pragma once

#include <glm/vec3.hpp>
#include <optional>

namespace atmosphere {

enum class CameraModel {
  kPerspective,  // pinhole: fov_rad is the horizontal field of view
  kFisheye,      // the all-sky hemisphere, equidistant: zenith at the centre, the
                 // horizon on the inscribed circle, +x (azimuth 0) up, +y left,
                 // as a sky camera looking up sees it
  kEquirect,     // 360 x 180 seen from inside: azimuth yaw + pi at the left edge
                 // down to yaw - pi at the right (yaw in the centre, +y left of
                 // +x as when standing), zenith at the top row, nadir at the bottom
  kCubemap,      // the six faces of a GL cube map in one horizontal cross image,
                 // 4 N x 3 N for faces of N pixels (environment_map.h); the six
                 // empty cells have no ray. World-aligned: yaw and pitch unused
};

// A camera's model and image; a plain value (SkyRenderer::draw() rejects a
// width or height < 1).
struct Camera {
  CameraModel model = CameraModel::kFisheye;
  int width = 512;                      // pixels
  int height = 512;                     // pixels
  double fov_rad = 1.5707963267948966;  // perspective only, (0, pi)
  double yaw_rad = 0.0;                 // azimuth of the view's centre (perspective, equirect)
  double pitch_rad = 0.0;               // elevation of the view's centre (perspective)
};

// The unit view direction through image position (x, y) in pixels from the
// top-left corner (pixel centres at +0.5), or nothing outside a fisheye's circle
// and in a cubemap cross's empty cells.
std::optional<glm::dvec3> view_direction(const Camera& camera, double x, double y);

// A unit direction from its elevation and azimuth (radians).
glm::dvec3 direction_from_angles(double elevation_rad, double azimuth_rad);

// What is looked at: the camera, where it stands and where the sun is.
struct SkyView {
  Camera camera;
  double altitude_m = 1.0;         // camera altitude above the ground, >= 0
  double sun_elevation_rad = 0.5;  // above the horizon, [-pi/2, pi/2]
  double sun_azimuth_rad = 0.0;
};

// The camera's planet-centred position, m: (0, 0, bottom_radius_m + altitude).
glm::dvec3 camera_position(double bottom_radius_m, const SkyView& view);
// The unit direction toward the sun.
glm::dvec3 sun_direction(const SkyView& view);
// The direction through the image's centre: the perspective camera's forward
// axis, the fisheye's zenith, the equirect's (yaw, elevation 0); for the cubemap,
// the axis of the cross's middle face, cube +Z (world -y). The GL fog modes
// measure eye-plane depth along it.
glm::dvec3 camera_forward(const Camera& camera);

}  // namespace atmosphere
