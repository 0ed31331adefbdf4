// The engine's camera: a position, a heading and a pitch, and a perspective
// projection, as matrices in OpenGL's conventions (column-major, the eye looks
// down its -z axis, right-handed). The engine's world is +y up, metres.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace example_engine {

struct EngineCamera {
  glm::dvec3 position{0.0, 150.0, 0.0};  // world, m
  double yaw_rad = 0.0;                  // heading: 0 looks along -z, positive turns toward +x
  double pitch_rad = 0.0;                // above the horizontal plane
  double fov_y_rad = 1.0;                // vertical field of view, (0, pi)
  double aspect = 16.0 / 9.0;            // width / height
  double near_m = 0.5;
  double far_m = 100e3;  // the standard-depth path's far plane; reversed Z has none
};

// World -> eye.
glm::dmat4 view_matrix(const EngineCamera& camera);

// Eye -> clip. Reversed Z (for glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)):
// NDC z = near / distance along -z, 1 at the near plane and 0 at infinity, so
// a float depth buffer keeps its precision where the depth values crowd (far
// away) and there is no far plane to clip the distant towers. Standard:
// glm::perspective's [-1, 1] depth between near_m and far_m.
glm::dmat4 projection_matrix(const EngineCamera& camera, bool reversed_z);

// The unit world direction of a heading and an elevation above the horizon
// (as yaw and pitch above): the sun's, e.g.
glm::dvec3 direction_from_angles(double azimuth_rad, double elevation_rad);

}  // namespace example_engine
