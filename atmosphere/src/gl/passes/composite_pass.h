// The composite pass (shaders/passes/composite.frag.glsl): the aerial
// perspective and fog in front of every scene point, blended into the caller's
// colour with dual-source blending (dst = inscatter + transmittance * dst).
#pragma once

#include "atmosphere/renderer.h"
#include "gl/gpu_atmosphere.h"
#include "gl/passes/aerial_volume_pass.h"
#include "gl/passes/full_screen_pass.h"

namespace atmosphere::gl {

class CompositePass {
 public:
  static Result<CompositePass> create(const GlApi& gl, const PassBindings& bindings,
                                      const PassVariant& variant);
  const PassVariant& variant() const { return variant_; }

  // Composites into `target` with the view block already uploaded; the scene
  // texture is read on texture unit bindings.texture_unit + 1 and, for a
  // variant with aerial_volume, `volume` on the next two. An error if the
  // framebuffer has more than one draw buffer.
  Status draw(const GpuAtmosphere& atmosphere, const AerialVolume* volume, GLuint vertex_array,
              const CompositeTarget& target) const;

 private:
  CompositePass(const GlApi& gl, const PassBindings& bindings, GlName program, GlName sampler)
      : gl_(&gl),
        bindings_(bindings),
        program_(std::move(program)),
        scene_sampler_(std::move(sampler)) {}
  const GlApi* gl_;
  PassBindings bindings_;
  PassVariant variant_;
  GlName program_;
  GlName scene_sampler_;
};

}  // namespace atmosphere::gl
