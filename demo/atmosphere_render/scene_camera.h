// The engine's view of the tool's perspective camera (camera.h) as a SceneView:
// the library's perspective_scene_view (scene_view.h) with the tool's near and
// far planes. A pixel's ray through its matrices is camera.h's view_direction
// through the same pixel centre, so that the GPU's scene and the reference's
// correspond pixel for pixel.
#pragma once

#include <glm/mat4x4.hpp>

#include "atmosphere/camera.h"
#include "atmosphere/scene_view.h"

namespace atmosphere_render {

// The near plane, m: small beside the demo's nearest object (100 m) and the
// ground straight below a camera at the default 1 m, and large enough that a
// standard 32-bit depth range keeps ~1% distance precision at 50 km.
constexpr double kNearPlaneM = 0.1;
// The far plane of a standard depth range, m (reversed Z has none): beyond the
// demo ground's far edge seen from 100 km up.
constexpr double kFarPlaneM = 200e3;

// `view.camera` must be CameraModel::kPerspective. kReversedZ gives an infinite
// far plane (for glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and a float depth
// buffer); kStandard a far plane at kFarPlaneM.
atmosphere::SceneView perspective_scene_view(const atmosphere::SkyView& view,
                                             atmosphere::DepthConvention depth);

// The camera's position in the world, m: (0, 0, altitude).
glm::dvec3 camera_world_position(const atmosphere::SkyView& view);

}  // namespace atmosphere_render
