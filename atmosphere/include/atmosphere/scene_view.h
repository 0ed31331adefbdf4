// The view of an engine's scene, as the engine has it: its view and projection
// matrices, its depth convention, its world units and up axis, and where its
// ground is on the planet. The renderer's sky pass and composite take the same
// SceneView, so that they agree at the far plane: geometry far away meets the
// sky without a seam.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "atmosphere/camera.h"
#include "atmosphere/result.h"

namespace atmosphere {

// How the engine's depth buffer maps distance to depth.
enum class DepthConvention {
  // OpenGL's default: NDC z in [-1, 1] from the near to the far plane, window
  // depth (z + 1) / 2 (glDepthRange(0, 1)); the far plane (cleared depth) is 1.
  kStandard,
  // Reversed Z with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE): NDC z = window
  // depth, 1 at the near plane and 0 at the far plane, which may be at infinity
  // (the usual pairing with a float depth buffer); cleared depth 0.
  kReversedZ,
};

// The world's up axis (the local zenith where the camera stands, when the
// ground is given by the camera's altitude).
enum class UpAxis { kPositiveY, kPositiveZ };

struct SceneView {
  // World -> eye and eye -> clip, OpenGL conventions (column-major, the eye
  // looks down its -z axis, right-handed), as the engine passes them to its own
  // shaders. The projection must be a perspective one (an infinite far plane
  // is fine); the view matrix a rigid motion (rotation and translation).
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  DepthConvention depth = DepthConvention::kStandard;
  double metres_per_unit = 1.0;  // world units to metres, > 0
  UpAxis up = UpAxis::kPositiveY;
  // Where the ground is: by default the planet lies straight below the camera,
  // whose altitude above the ground is camera_altitude_m (a flat-world engine:
  // the atmosphere moves with the camera); or, when planet_centre is set, the
  // planet's centre in world coordinates (world units), and the camera's
  // altitude follows from where it is.
  double camera_altitude_m = 1.0;  // m, >= 0
  std::optional<glm::dvec3> planet_centre;
  // The unit direction toward the sun, in world coordinates.
  glm::dvec3 sun_direction{0.0, 1.0, 0.0};
};

// The world's up axis as a unit vector.
glm::dvec3 up_vector(UpAxis up);
// The camera's position in world coordinates (world units), from the view
// matrix.
glm::dvec3 camera_world_position(const SceneView& view);
// The camera's position relative to the planet's centre, in metres, along the
// world's axes.
glm::dvec3 camera_planet_position(const SceneView& view, double bottom_radius_m);
// The SceneView of a camera.h perspective camera (`view.camera.model` must be
// kPerspective), as an engine would set it up: +z up, metres as world units, the
// camera at (0, 0, altitude) above a ground at z = 0 (camera_altitude_m), the
// view matrix from camera.h's frame (forward = direction_from_angles(pitch,
// yaw), right = (sin yaw, -cos yaw, 0), up = right x forward) and a projection
// with its horizontal field of view, so that a pixel's ray through the matrices
// is camera.h's view_direction through the same pixel centre. kReversedZ has an
// infinite far plane (for glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)),
// kStandard its far plane at far_m. near_m, far_m in metres, 0 < near < far.
SceneView perspective_scene_view(const SkyView& view, DepthConvention depth, double near_m,
                                 double far_m);

// Checks the fields (finite matrices, a perspective projection, a positive
// scale, a unit sun direction, a valid altitude or centre). `bottom_radius_m`
// is the planet's radius (a planet_centre must leave the camera above the
// ground).
Status validate(const SceneView& view, double bottom_radius_m);

}  // namespace atmosphere
