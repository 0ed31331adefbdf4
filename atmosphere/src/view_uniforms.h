// The shaders' per-draw view block (shader::ViewParameters) from the public
// views: a SkyView (camera.h's models, the camera on the planet's +z axis) or
// an engine's SceneView (scene_view.h). The quadrature and output fields are
// left for the caller to fill (see make_view_parameters' callers).
#pragma once

#include "atmosphere/camera.h"
#include "atmosphere/scene_view.h"
#include "shader_types.h"

namespace atmosphere {

// `width` x `height` is the viewport the view is drawn into (pixels), at (x, y).
struct ViewportRect {
  int x = 0;
  int y = 0;
  int width = 1;
  int height = 1;
};

shader::ViewParameters make_view_parameters(double bottom_radius_m, const SkyView& view,
                                            const ViewportRect& viewport);
shader::ViewParameters make_view_parameters(double bottom_radius_m, const SceneView& view,
                                            const ViewportRect& viewport);

}  // namespace atmosphere
