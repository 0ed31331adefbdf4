#include "scene_camera.h"

namespace atmosphere_render {

glm::dvec3 camera_world_position(const atmosphere::SkyView& view) {
  return {0.0, 0.0, view.altitude_m};
}

atmosphere::SceneView perspective_scene_view(const atmosphere::SkyView& view,
                                             atmosphere::DepthConvention depth) {
  return atmosphere::perspective_scene_view(view, depth, kNearPlaneM, kFarPlaneM);
}

}  // namespace atmosphere_render
