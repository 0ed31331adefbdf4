#include "gl/passes/sky_pass.h"

namespace atmosphere::gl {

Result<SkyPass> SkyPass::create(const GlApi& gl, const PassBindings& bindings,
                                const PassVariant& variant) {
  Result<GlName> program = build_full_screen_program(
      gl, "sky.frag.glsl", variant, bindings,
      {{"u_transmittance", bindings.texture_unit}, {"u_sky_view", bindings.texture_unit + 1}});
  if (!program) return Error{program.message()};
  SkyPass pass(gl, bindings, std::move(program).value());
  pass.variant_ = variant;
  return pass;
}

void SkyPass::draw(const GpuAtmosphere& atmosphere, const SkyViewTable* sky_view,
                   GLuint vertex_array, const DrawTarget& target, GLenum depth_func) const {
  const GlApi& gl = *gl_;
  GlStateScope scope(
      gl, full_screen_pass_state(bindings_, {bindings_.texture_unit, bindings_.texture_unit + 1},
                                 false));
  begin_full_screen_pass(gl, target.framebuffer, target.viewport, program_.get(), vertex_array);
  if (depth_func != 0) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(depth_func);
  }
  atmosphere.bind();
  if (sky_view != nullptr) sky_view->bind(bindings_.texture_unit + 1);
  draw_full_screen_triangle(gl);
}

}  // namespace atmosphere::gl
