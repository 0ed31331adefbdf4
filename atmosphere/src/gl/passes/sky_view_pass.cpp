#include "gl/passes/sky_view_pass.h"

namespace atmosphere::gl {

Result<SkyViewTable> SkyViewTable::create(const GlApi& gl, const PassBindings& bindings,
                                          const PassVariant& variant, int width, int height) {
  Result<GlName> program =
      build_full_screen_program(gl, "sky_view_table.frag.glsl", variant, bindings,
                                {{"u_transmittance", bindings.texture_unit}});
  if (!program) return Error{program.message()};
  SkyViewTable table;
  table.gl_ = &gl;
  table.bindings_ = bindings;
  table.variant_ = variant;
  table.width_ = width;
  table.height_ = height;
  table.program_ = std::move(program).value();
  table.texture_ = make_texture(gl);
  table.framebuffer_ = make_framebuffer(gl);
  table.sampler_ = make_linear_clamp_sampler(gl);
  GlStateDeclaration declared;
  declared.texture_units = {bindings.texture_unit + 1};
  declared.framebuffers = true;
  // The storage is allocated without data, but a caller's pixel unpack buffer
  // would be read from: it is unbound (and restored) for the allocation.
  declared.unpack = true;
  GlStateScope scope(gl, declared);
  set_default_unpack_state(gl);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + bindings.texture_unit + 1));
  gl.BindTexture(GL_TEXTURE_2D, table.texture_.get());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, table.framebuffer_.get());
  gl.FramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                          table.texture_.get(), 0);
  const GLenum status = gl.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return Error{"atmosphere renderer: the sky-view table's framebuffer is incomplete (status " +
                 std::to_string(status) + ")"};
  }
  if (Status s = check_gl_errors(gl, "creating the sky-view table"); !s) return Error{s.message()};
  return table;
}

void SkyViewTable::build(const GpuAtmosphere& atmosphere, GLuint vertex_array) const {
  const GlApi& gl = *gl_;
  GlStateScope scope(gl, full_screen_pass_state(bindings_, {bindings_.texture_unit}, false));
  begin_full_screen_pass(gl, framebuffer_.get(), {0, 0, width_, height_}, program_.get(),
                         vertex_array);
  atmosphere.bind();
  draw_full_screen_triangle(gl);
}

void SkyViewTable::bind(int unit) const {
  const GlApi& gl = *gl_;
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  gl.BindTexture(GL_TEXTURE_2D, texture_.get());
  gl.BindSampler(static_cast<GLuint>(unit), sampler_.get());
}

}  // namespace atmosphere::gl
