#include "gl/passes/composite_pass.h"

#include <string>
#include <vector>

namespace atmosphere::gl {

Result<CompositePass> CompositePass::create(const GlApi& gl, const PassBindings& bindings,
                                            const PassVariant& variant) {
  Result<GlName> program =
      build_full_screen_program(gl, "composite.frag.glsl", variant, bindings,
                                {{"u_transmittance", bindings.texture_unit},
                                 {"u_scene_depth", bindings.texture_unit + 1},
                                 {"u_aerial_inscatter", bindings.texture_unit + 2},
                                 {"u_aerial_transmittance", bindings.texture_unit + 3}});
  if (!program) return Error{program.message()};
  // The scene texture is read with texelFetch, exactly, whatever the caller's
  // texture parameters say (a depth texture may compare: the sampler turns that
  // off).
  GlName sampler = make_sampler(gl);
  gl.SamplerParameteri(sampler.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.SamplerParameteri(sampler.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.SamplerParameteri(sampler.get(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
  CompositePass pass(gl, bindings, std::move(program).value(), std::move(sampler));
  pass.variant_ = variant;
  return pass;
}

Status CompositePass::draw(const GpuAtmosphere& atmosphere, const AerialVolume* volume,
                           GLuint vertex_array, const CompositeTarget& target) const {
  const GlApi& gl = *gl_;
  const int scene_unit = bindings_.texture_unit + 1;
  std::vector<int> units = {bindings_.texture_unit, scene_unit};
  if (volume != nullptr) units.insert(units.end(), {scene_unit + 1, scene_unit + 2});
  GlStateScope scope(gl, full_screen_pass_state(bindings_, units, true));
  begin_full_screen_pass(gl, target.framebuffer, target.viewport, program_.get(), vertex_array);
  // Dual-source blending writes one draw buffer (GL_MAX_DUAL_SOURCE_DRAW_BUFFERS
  // is 1 on every implementation seen); more would be GL_INVALID_OPERATION.
  GLint max_draw_buffers = 1;
  gl.GetIntegerv(GL_MAX_DRAW_BUFFERS, &max_draw_buffers);
  for (GLint i = 1; i < max_draw_buffers; ++i) {
    GLint buffer = GL_NONE;
    gl.GetIntegerv(GL_DRAW_BUFFER0 + i, &buffer);
    if (buffer != GL_NONE) {
      return Error{"atmosphere renderer: composite target framebuffer " +
                   std::to_string(target.framebuffer) + " has draw buffer " + std::to_string(i) +
                   " enabled; the composite blends into one: give it a framebuffer whose only "
                   "draw buffer is the scene's colour"};
    }
  }
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_ONE, GL_SRC1_COLOR, GL_ZERO, GL_ONE);
  gl.BlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
  atmosphere.bind();
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + scene_unit));
  gl.BindTexture(GL_TEXTURE_2D, target.scene_texture);
  gl.BindSampler(static_cast<GLuint>(scene_unit), scene_sampler_.get());
  if (volume != nullptr) volume->bind(scene_unit + 1);
  draw_full_screen_triangle(gl);
  return {};
}

}  // namespace atmosphere::gl
