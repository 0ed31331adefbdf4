// The sky-view table (shaders/shared/sky_view.glsl), built on the GPU by a
// full-screen pass (shaders/passes/sky_view_table.frag.glsl) into a
// GL_TEXTURE_2D of RGBA32F, width x height texels: the sky's radiance for
// one camera altitude and sun elevation.
#pragma once

#include "gl/gpu_atmosphere.h"
#include "gl/passes/full_screen_pass.h"
#include "shader_types.h"

namespace atmosphere::gl {

class SkyViewTable {
 public:
  // A program for `variant` and a table of width x height texels (height even,
  // both >= 2).
  static Result<SkyViewTable> create(const GlApi& gl, const PassBindings& bindings,
                                     const PassVariant& variant, int width, int height);

  // Renders the table for `view` (its camera on the +z axis, the sun in the x-z
  // plane, the quadrature and the table's size set; see the renderer), the
  // view block uploaded by the caller.
  void build(const GpuAtmosphere& atmosphere, GLuint vertex_array) const;

  // Binds the table on texture unit `unit` with a linear, clamped sampler (the
  // caller declared that state).
  void bind(int unit) const;

  const PassVariant& variant() const { return variant_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  SkyViewTable() = default;
  const GlApi* gl_ = nullptr;
  PassBindings bindings_;
  PassVariant variant_;
  int width_ = 0;
  int height_ = 0;
  GlName program_;
  GlName texture_;
  GlName framebuffer_;
  GlName sampler_;
};

}  // namespace atmosphere::gl
