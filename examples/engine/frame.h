// One frame of the engine, and where the atmosphere module enters it. The
// engine owns everything here: the framebuffers (an RGBA32F linear colour and
// a 32-bit float depth), its geometry and tone-map programs, its camera. The
// module draws into the engine's framebuffers and reads its depth texture.
//
// Per frame, in order (Frame::render):
//  1. The engine's opaque pass into [colour + depth]: clear the depth to the
//     far plane (0 for reversed Z, 1 for standard), draw the geometry with its
//     own lighting, in cd m^-2 (lighting.h).
//  2. SkyRenderer::draw(SceneView, {framebuffer [colour + depth]}): the sky,
//     drawn at the far plane with the depth test on and depth writes off, so
//     it lands only where step 1 left the depth at the far plane. Writes the
//     colour there (linear sRGB, cd m^-2, alpha 1); reads the depth test only.
//  3. SkyRenderer::composite(SceneView, {framebuffer [colour only], depth
//     texture}): the aerial perspective and fog between the camera and every
//     geometry pixel, C <- T C + S, blended into the colour (dual-source
//     blending). Reads the depth texture with texelFetch (it must not be
//     attached to the target framebuffer: a feedback loop); leaves the sky
//     pixels as they are.
//  4. The engine's tone map of the colour into the display (window or an
//     offscreen RGBA8 target). Transparent geometry, particles and UI would go
//     between 3 and 4, drawn over the composited colour.
// The module restores every piece of GL state it changes (renderer.h lists
// them), so the engine's bindings, enables and masks after 2 and 3 are what it
// set before them; it never touches glClipControl, which the engine sets.
#pragma once

#include <cstdint>
#include <glm/vec4.hpp>
#include <vector>

#include "atmosphere/lighting.h"
#include "atmosphere/renderer.h"
#include "atmosphere/result.h"
#include "atmosphere/scene_view.h"
#include "gl_functions.h"
#include "gl_objects.h"
#include "scene.h"

namespace example_engine {

// What the engine's own passes need to know this frame.
struct FrameInputs {
  atmosphere::SceneView view;  // the camera, its depth convention, the sun, the planet
  atmosphere::SunLight sun;    // for the geometry's lighting (lighting.h)
  glm::dvec3 sky_lux_up{0.0};  // the sky's irradiance on a horizontal surface, lx (lighting.h)
  double exposure = 1.0;       // cd^-1 m^2: scene luminance -> tone mapper input
};

// Read-backs of one frame, for the scripted run's checks (rows bottom to top,
// as glReadPixels gives them; RGBA).
struct FrameCapture {
  std::vector<glm::vec4> geometry;    // after step 1: alpha 1 where geometry is, 0 elsewhere
  std::vector<glm::vec4> composited;  // after step 3: linear sRGB, cd m^-2
  std::vector<std::uint8_t> display;  // after step 4: the tone-mapped sRGB bytes
};

// What the module rebuilt, skipped and ran in one frame: its last_report()
// after draw() and after composite().
struct FrameReport {
  atmosphere::RenderReport sky;
  atmosphere::RenderReport composite;
};

class Frame {
 public:
  // The frame's GL objects for a width x height image in the current context.
  // The tone map writes to the window's default framebuffer, or with
  // `offscreen_display` (headless) to an RGBA8 framebuffer of the frame's own.
  static atmosphere::Result<Frame> create(const Gl& gl, const Scene& scene, int width, int height,
                                          bool reversed_z, bool offscreen_display);

  // Steps 1-4; with `capture`, also reads the frame back (which waits for the GPU).
  atmosphere::Result<FrameReport> render(atmosphere::SkyRenderer& renderer,
                                         const FrameInputs& inputs,
                                         const atmosphere::DrawOptions& sky_options,
                                         const atmosphere::CompositeOptions& composite_options,
                                         FrameCapture* capture);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Frame() = default;
  void draw_geometry(const FrameInputs& inputs) const;
  void tone_map(double exposure) const;
  std::vector<glm::vec4> read_linear() const;
  std::vector<std::uint8_t> read_display() const;

  const Gl* gl_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  bool reversed_z_ = false;
  GlName colour_;                 // GL_RGBA32F, linear sRGB, cd m^-2
  GlName depth_;                  // GL_DEPTH_COMPONENT32F
  GlName scene_framebuffer_;      // colour + depth: steps 1 and 2
  GlName composite_framebuffer_;  // colour only: step 3
  GlName display_colour_;         // GL_RGBA8, headless only
  GlName display_framebuffer_;    // 0 (the window's) unless headless
  GlName geometry_program_;
  GlName tone_map_program_;
  GlName mesh_vertex_array_;
  GlName mesh_vertices_;
  GlName mesh_indices_;
  GlName empty_vertex_array_;  // for the full-screen triangle
  GLsizei index_count_ = 0;
};

}  // namespace example_engine
