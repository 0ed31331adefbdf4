// The demo scene drawn as an engine draws a frame, through the library's public
// API only: the tool's GL objects (engine_gl.h) hold an RGBA32F colour and a
// depth texture (reversed Z with an infinite far plane and a 32-bit float depth
// where the context has glClipControl, else OpenGL's standard depth); a frame
// is the geometry into colour + depth, the sky where the depth is at the far
// plane (SkyRenderer::draw(SceneView)), then the aerial perspective and fog over
// the geometry (composite(SceneView) into a second framebuffer holding only the
// colour, reading the depth texture). `render --scene demo` draws one frame;
// `bench` times many; atmosphere-demo draws one per window frame and shows the
// colour texture (colour_texture()) tone-mapped in its window.
#pragma once

#include <optional>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"
#include "atmosphere/renderer.h"
#include "atmosphere/result.h"
#include "demo_scene.h"
#include "engine_gl.h"

namespace atmosphere_render {

// What the renderer rebuilt, skipped and used in one frame: its last_report()
// after draw() (the sky pass) and after composite() (the aerial perspective and
// fog), each with its summary() line.
struct DemoFrameReport {
  atmosphere::RenderReport sky;
  atmosphere::RenderReport composite;
  bool sky_view_built() const { return sky.sky_view_built; }
  bool sky_view_used() const { return sky.sky_view_used; }
  bool aerial_volume_built() const { return composite.aerial_volume_built; }
  bool aerial_volume_used() const { return composite.aerial_volume_used; }
};

class DemoFrame {
 public:
  // The frame's GL objects in the current context, for a width x height image.
  static atmosphere::Result<DemoFrame> create(const EngineGl& gl, const DemoScene& scene, int width,
                                              int height);

  // Replaces the geometry (e.g. the scene shaded for another sun).
  atmosphere::Status set_scene(const DemoScene& scene);

  // One frame of `view`, whose camera must be perspective and of the frame's
  // size: clear, geometry, sky, composite.
  atmosphere::Result<DemoFrameReport> draw(atmosphere::SkyRenderer& renderer,
                                           const atmosphere::SkyView& view,
                                           const atmosphere::DrawOptions& draw_options,
                                           const atmosphere::CompositeOptions& composite_options);

  // The colour of the last frame, rows from the top.
  atmosphere::Result<atmosphere::Image> read() const;

  // The framebuffer holding only the frame's colour (what the composite draws into).
  unsigned colour_framebuffer() const { return composite_framebuffer_.get(); }
  // The frame's colour: RGBA32F, linear sRGB in cd m^-2, alpha 1 (nearest filtering).
  unsigned colour_texture() const { return colour_.get(); }
  bool reversed_z() const { return reversed_z_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  DemoFrame() = default;
  const EngineGl* gl_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  bool reversed_z_ = false;
  GlObject colour_;
  GlObject depth_;
  GlObject scene_framebuffer_;      // colour + depth: geometry and sky
  GlObject composite_framebuffer_;  // colour only: the composite reads the depth
  std::optional<GeometryPass> geometry_;
};

}  // namespace atmosphere_render
