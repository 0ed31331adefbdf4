#include "gl/passes/layered_table.h"

#include <algorithm>

#include "gl/core/gl_state.h"

namespace atmosphere::gl {

Result<GlName> make_table_texture(const GlApi& gl, int unit, const TableSize& size,
                                  const std::string& what) {
  GlName texture = make_texture(gl);
  GlStateDeclaration declared;
  declared.texture_units = {unit};
  declared.unpack = true;  // a null pointer reads a bound pixel-unpack buffer
  GlStateScope scope(gl, declared);
  set_default_unpack_state(gl);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, texture.get());
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, size.width, size.height, size.layers, 0,
                GL_RGBA, GL_FLOAT, nullptr);
  if (Status s = check_gl_errors(gl, "creating " + what); !s) return Error{s.message()};
  return texture;
}

Result<LayeredTableDraws> LayeredTableDraws::create(
    const GlApi& gl, const PassBindings& bindings, GLuint texture, const TableSize& size,
    const std::string& fragment_name, const std::vector<std::string>& defines,
    const std::vector<std::pair<std::string, int>>& samplers, const std::string& what, int groups) {
  LayeredTableDraws draws;
  draws.gl_ = &gl;
  draws.bindings_ = bindings;
  draws.size_ = size;
  GLint max_draw_buffers = 1;
  GLint max_attachments = 1;
  gl.GetIntegerv(GL_MAX_DRAW_BUFFERS, &max_draw_buffers);
  gl.GetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &max_attachments);
  const int bands = size.layers / groups;
  const int per_draw =
      std::max(std::clamp(std::min(max_draw_buffers, max_attachments), 1, 8) / groups, 1);
  GlStateDeclaration declared;
  declared.framebuffers = true;
  GlStateScope scope(gl, declared);
  for (int first = 0; first < bands; first += per_draw) {
    Draw draw;
    draw.first = first;
    draw.count = std::min(per_draw, bands - first);
    std::vector<std::string> draw_defines = defines;
    draw_defines.push_back("ATMOSPHERE_TABLE_FIRST_BAND " + std::to_string(draw.first));
    draw_defines.push_back("ATMOSPHERE_TABLE_OUTPUTS " + std::to_string(draw.count));
    Result<GlName> program =
        build_pass_program(gl, "table.vert.glsl", fragment_name, draw_defines, bindings, samplers);
    if (!program) return Error{program.message()};
    draw.program = std::move(program).value();
    draw.framebuffer = make_framebuffer(gl);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, draw.framebuffer.get());
    std::vector<GLenum> buffers;
    for (int g = 0; g < groups; ++g) {
      for (int k = 0; k < draw.count; ++k) {
        const auto attachment = static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + buffers.size());
        gl.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, attachment, texture, 0,
                                   g * bands + draw.first + k);
        buffers.push_back(attachment);
      }
    }
    gl.DrawBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
    const GLenum status = gl.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      return Error{"atmosphere renderer: " + what + "'s framebuffer is incomplete (status 0x" +
                   std::to_string(status) + ")"};
    }
    draws.draws_.push_back(std::move(draw));
  }
  draws.vertex_array_ = make_vertex_array(gl);
  return draws;
}

void LayeredTableDraws::run(GlStateDeclaration declared, const std::function<void()>& bind) const {
  const GlApi& gl = *gl_;
  const GlStateDeclaration pass = full_screen_pass_state(bindings_, {}, false);
  declared.program = pass.program;
  declared.vertex_array = pass.vertex_array;
  declared.framebuffers = pass.framebuffers;
  declared.viewport = pass.viewport;
  declared.raster = pass.raster;
  declared.depth = pass.depth;
  declared.uniform_binding_first = pass.uniform_binding_first;
  declared.uniform_binding_count = pass.uniform_binding_count;
  GlStateScope scope(gl, declared);
  for (const Draw& draw : draws_) {
    begin_full_screen_pass(gl, draw.framebuffer.get(), {0, 0, size_.width, size_.height},
                           draw.program.get(), vertex_array_.get());
    bind();
    draw_full_screen_triangle(gl);
  }
}

std::vector<float> read_table_texture(const GlApi& gl, int unit, GLuint texture,
                                      const TableSize& size) {
  std::vector<float> data(static_cast<std::size_t>(size.width) *
                              static_cast<std::size_t>(size.height) *
                              static_cast<std::size_t>(size.layers) * 4,
                          0.0f);
  GlStateDeclaration declared;
  declared.texture_units = {unit};
  declared.pack = true;
  GlStateScope scope(gl, declared);
  set_default_pack_state(gl);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, texture);
  gl.GetTexImage(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA, GL_FLOAT, data.data());
  return data;
}

}  // namespace atmosphere::gl
