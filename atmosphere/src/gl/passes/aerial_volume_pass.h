// The aerial-perspective volume (shaders/shared/aerial_volume.glsl), built on
// the GPU one slice at a time by a full-screen pass
// (shaders/passes/aerial_volume.frag.glsl) into two GL_TEXTURE_3D of RGBA32F,
// width x height x depth texels: the in-scattering and the transmittance
// between the camera and each slice's distance, for one view.
#pragma once

#include "gl/gpu_atmosphere.h"
#include "gl/passes/full_screen_pass.h"
#include "shader_types.h"

namespace atmosphere::gl {

class AerialVolume {
 public:
  // A program for `variant` and two volumes of width x height x depth texels
  // (each >= 2).
  static Result<AerialVolume> create(const GlApi& gl, const PassBindings& bindings,
                                     const PassVariant& variant, int width, int height, int depth);

  // Renders every slice for `view` (the composite's view, with the volume's
  // size, maximum distance and quadrature set; see the renderer): the view
  // block is uploaded once per slice, its aerial_volume_slice set.
  void build(const GpuAtmosphere& atmosphere, shader::ViewParameters view,
             GLuint vertex_array) const;

  // Binds the in-scattering volume on texture unit `unit` and the
  // transmittance volume on `unit` + 1, with a linear, clamped sampler (the
  // caller declared that state).
  void bind(int unit) const;

  const PassVariant& variant() const { return variant_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int depth() const { return depth_; }

 private:
  AerialVolume() = default;
  const GlApi* gl_ = nullptr;
  PassBindings bindings_;
  PassVariant variant_;
  int width_ = 0;
  int height_ = 0;
  int depth_ = 0;
  GlName program_;
  GlName inscatter_;
  GlName transmittance_;
  GlName framebuffer_;
  GlName sampler_;
};

}  // namespace atmosphere::gl
