// A few pixels of a captured frame, written as JSON for the scripted run's
// checks (tests/package/): the sky at the top of the image, each tower and the
// sky just above it, with whether the engine's geometry covers the pixel, its
// colour before the module's passes (the engine's own shading, cd m^-2) and
// after them, and as displayed (sRGB 8-bit). The positions come from the
// engine's own camera and scene, so a checker needs no knowledge of the layout.
#pragma once

#include <string>

#include "atmosphere/result.h"
#include "atmosphere/scene_view.h"
#include "frame.h"
#include "scene.h"

namespace example_engine {

struct ProbeContext {
  std::string depth;  // "reversed-z" or "standard"
  std::string gl_version;
  double exposure = 0.0;  // cd^-1 m^2
};

atmosphere::Status write_frame_probes(const std::string& path, const Scene& scene,
                                      const atmosphere::SceneView& view,
                                      const FrameCapture& capture, int width, int height,
                                      const ProbeContext& context);

}  // namespace example_engine
