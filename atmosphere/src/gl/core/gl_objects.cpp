#include "gl/core/gl_objects.h"

#include <utility>

namespace atmosphere::gl {

GlName& GlName::operator=(GlName&& other) noexcept {
  if (this != &other) {
    reset();
    gl_ = std::exchange(other.gl_, nullptr);
    name_ = std::exchange(other.name_, 0);
    deleter_ = std::exchange(other.deleter_, nullptr);
  }
  return *this;
}

void GlName::reset() {
  if (name_ != 0 && gl_ != nullptr && deleter_ != nullptr) deleter_(*gl_, name_);
  name_ = 0;
}

GlName make_texture(const GlApi& gl) {
  GLuint name = 0;
  gl.GenTextures(1, &name);
  return GlName(gl, name, [](const GlApi& g, GLuint n) { g.DeleteTextures(1, &n); });
}

GlName make_buffer(const GlApi& gl) {
  GLuint name = 0;
  gl.GenBuffers(1, &name);
  return GlName(gl, name, [](const GlApi& g, GLuint n) { g.DeleteBuffers(1, &n); });
}

GlName make_vertex_array(const GlApi& gl) {
  GLuint name = 0;
  gl.GenVertexArrays(1, &name);
  return GlName(gl, name, [](const GlApi& g, GLuint n) { g.DeleteVertexArrays(1, &n); });
}

GlName make_sampler(const GlApi& gl) {
  GLuint name = 0;
  gl.GenSamplers(1, &name);
  return GlName(gl, name, [](const GlApi& g, GLuint n) { g.DeleteSamplers(1, &n); });
}

GlName make_linear_clamp_sampler(const GlApi& gl) {
  GlName sampler = make_sampler(gl);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
    gl.SamplerParameteri(sampler.get(), wrap, GL_CLAMP_TO_EDGE);
  }
  gl.SamplerParameteri(sampler.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.SamplerParameteri(sampler.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return sampler;
}

GlName make_framebuffer(const GlApi& gl) {
  GLuint name = 0;
  gl.GenFramebuffers(1, &name);
  return GlName(gl, name, [](const GlApi& g, GLuint n) { g.DeleteFramebuffers(1, &n); });
}

GlName adopt_program(const GlApi& gl, GLuint program) {
  return GlName(gl, program, [](const GlApi& g, GLuint n) { g.DeleteProgram(n); });
}

}  // namespace atmosphere::gl
