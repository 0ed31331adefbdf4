#include "gl_objects.h"

namespace example_engine {

using atmosphere::Error;
using atmosphere::Result;

namespace {

Result<GlName> compile(const Gl& gl, GLenum type, const char* source, const std::string& what) {
  GlName shader(gl.CreateShader(type), gl.DeleteShader);
  gl.ShaderSource(shader.get(), 1, &source, nullptr);
  gl.CompileShader(shader.get());
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader.get(), sizeof log, nullptr, log);
    return Error{what + ": the " + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                 " shader does not compile: " + log};
  }
  return shader;
}

}  // namespace

Result<GlName> make_texture(const Gl& gl, GLenum internal_format, GLenum format, GLenum type,
                            int width, int height) {
  while (gl.GetError() != GL_NO_ERROR) {
  }
  GLuint name = 0;
  gl.GenTextures(1, &name);
  GlName texture(name, [del = gl.DeleteTextures](GLuint n) { del(1, &n); });
  gl.BindTexture(GL_TEXTURE_2D, name);
  gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), width, height, 0, format,
                type, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return Error{"cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                 " texture of format " + gl_hex(internal_format) + ": GL error " + gl_hex(error)};
  }
  return texture;
}

Result<GlName> make_framebuffer(const Gl& gl, GLuint colour, GLuint depth) {
  GLuint name = 0;
  gl.GenFramebuffers(1, &name);
  GlName framebuffer(name, [del = gl.DeleteFramebuffers](GLuint n) { del(1, &n); });
  gl.BindFramebuffer(GL_FRAMEBUFFER, name);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
  if (depth != 0) {
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
  }
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return Error{"framebuffer incomplete (status " + gl_hex(status) + ")"};
  }
  return framebuffer;
}

Result<GlName> make_program(const Gl& gl, const std::string& what, const char* vertex_source,
                            const char* fragment_source,
                            const std::vector<std::pair<GLuint, const char*>>& attributes) {
  Result<GlName> vs = compile(gl, GL_VERTEX_SHADER, vertex_source, what);
  if (!vs) return Error{vs.message()};
  Result<GlName> fs = compile(gl, GL_FRAGMENT_SHADER, fragment_source, what);
  if (!fs) return Error{fs.message()};
  GlName program(gl.CreateProgram(), gl.DeleteProgram);
  gl.AttachShader(program.get(), vs->get());
  gl.AttachShader(program.get(), fs->get());
  for (const auto& [location, name] : attributes) {
    gl.BindAttribLocation(program.get(), location, name);
  }
  gl.LinkProgram(program.get());
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    gl.GetProgramInfoLog(program.get(), sizeof log, nullptr, log);
    return Error{what + ": the program does not link: " + log};
  }
  return program;
}

}  // namespace example_engine
