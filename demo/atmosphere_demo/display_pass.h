// Shows the demo's frame in the window: the frame's linear colour (an RGBA32F
// texture, linear sRGB in cd m^-2) tone-mapped and sRGB-encoded by one
// full-screen triangle into the bound draw framebuffer, with the same curve as
// the PNG files (colour.h: tone_map 1 - exp(-exposure x), then the sRGB
// transfer function), so that the window shows what a screenshot writes.
#pragma once

#include "atmosphere/result.h"
#include "engine_gl.h"

namespace atmosphere_demo {

class DisplayPass {
 public:
  static atmosphere::Result<DisplayPass> create(const atmosphere_render::EngineGl& gl);
  // Draws `texture` over the viewport (0, 0, width, height) of the default
  // framebuffer; texture unit 0 and the program are left unbound.
  void draw(unsigned texture, int width, int height, double exposure) const;

 private:
  const atmosphere_render::EngineGl* gl_ = nullptr;
  atmosphere_render::GlObject program_;
  atmosphere_render::GlObject vertex_array_;
  int exposure_location_ = -1;
};

}  // namespace atmosphere_demo
