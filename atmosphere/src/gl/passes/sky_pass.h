// The sky pass (shaders/passes/sky.frag.glsl): what every pixel's view ray sees
// of the sky, drawn as a full-screen triangle into the caller's framebuffer.
#pragma once

#include "atmosphere/renderer.h"
#include "gl/gpu_atmosphere.h"
#include "gl/passes/full_screen_pass.h"
#include "gl/passes/sky_view_pass.h"

namespace atmosphere::gl {

class SkyPass {
 public:
  static Result<SkyPass> create(const GlApi& gl, const PassBindings& bindings,
                                const PassVariant& variant);
  const PassVariant& variant() const { return variant_; }

  // Draws into `target` with the view block already uploaded. `depth_func`: 0
  // draws every pixel; GL_LEQUAL or GL_GEQUAL draws (at the far plane, see
  // fullscreen.vert.glsl) only where the framebuffer's depth test passes.
  // `sky_view`: the table a variant with sky_view_table looks up (on texture
  // unit bindings.texture_unit + 1).
  void draw(const GpuAtmosphere& atmosphere, const SkyViewTable* sky_view, GLuint vertex_array,
            const DrawTarget& target, GLenum depth_func) const;

 private:
  SkyPass(const GlApi& gl, const PassBindings& bindings, GlName program)
      : gl_(&gl), bindings_(bindings), program_(std::move(program)) {}
  const GlApi* gl_;
  PassBindings bindings_;
  PassVariant variant_;
  GlName program_;
};

}  // namespace atmosphere::gl
