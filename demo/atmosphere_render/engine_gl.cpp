#include "engine_gl.h"

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace atmosphere_render {

using atmosphere::Error;
using atmosphere::Result;

namespace {

std::string hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", value);
  return text;
}

// Clears errors left by earlier calls, so that a check after a step sees that
// step's own.
void drain_errors(const EngineGl& gl) {
  while (gl.GetError() != GL_NO_ERROR) {
  }
}

bool has_extension(const EngineGl& gl, const char* name) {
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* extension =
        reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (extension != nullptr && std::strcmp(extension, name) == 0) return true;
  }
  return false;
}

// The vertex layout of the geometry pass: position (world, m) and colour.
struct Vertex {
  float position[3];
  float colour[3];
};

constexpr GLuint kPositionAttribute = 0;
constexpr GLuint kColourAttribute = 1;

constexpr const char* kVertexShader = R"(#version 330 core
uniform mat4 u_world_to_clip;
in vec3 a_position;  // world, m
in vec3 a_colour;    // linear sRGB, cd m^-2
flat out vec3 v_colour;
void main() {
  gl_Position = u_world_to_clip * vec4(a_position, 1.0);
  v_colour = a_colour;
}
)";
// Flat: one colour per triangle, exactly the value the ray caster returns.
constexpr const char* kFragmentShader = R"(#version 330 core
flat in vec3 v_colour;
out vec4 colour;
void main() { colour = vec4(v_colour, 1.0); }
)";

Result<GlObject> compile(const EngineGl& gl, GLenum type, const char* source,
                         const std::string& what) {
  GlObject shader(gl.CreateShader(type), gl.DeleteShader);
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

Result<EngineGl> EngineGl::load(const atmosphere::GlProcLoader& loader) {
  EngineGl gl;
#define ATMOSPHERE_RENDER_GL_LOAD(type, name)                            \
  gl.name = reinterpret_cast<type>(loader("gl" #name));                  \
  if (gl.name == nullptr) {                                              \
    return Error{"the GL loader does not provide gl" #name               \
                 " (the GPU backend needs an OpenGL 3.3 core context)"}; \
  }
  ATMOSPHERE_RENDER_GL_FUNCTIONS(ATMOSPHERE_RENDER_GL_LOAD)
#undef ATMOSPHERE_RENDER_GL_LOAD
  GLint major = 0;
  GLint minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  // A loader may return an address for any name it knows, supported or not:
  // the version or the extension says whether the context has it.
  if (major > 4 || (major == 4 && minor >= 5) || has_extension(gl, "GL_ARB_clip_control")) {
    gl.ClipControl = reinterpret_cast<PFNGLCLIPCONTROLPROC>(loader("glClipControl"));
  }
  return gl;
}

Result<GlObject> make_texture(const EngineGl& gl, GLenum internal_format, GLenum format, int width,
                              int height) {
  drain_errors(gl);
  GLuint name = 0;
  gl.GenTextures(1, &name);
  GlObject texture(name, [del = gl.DeleteTextures](GLuint n) { del(1, &n); });
  gl.BindTexture(GL_TEXTURE_2D, name);
  gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), width, height, 0, format,
                GL_FLOAT, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return Error{"cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                 " texture of internal format " + hex(internal_format) + ": GL error " +
                 hex(error)};
  }
  return texture;
}

Result<GlObject> make_framebuffer(const EngineGl& gl, GLuint colour, GLuint depth) {
  GLuint name = 0;
  gl.GenFramebuffers(1, &name);
  GlObject framebuffer(name, [del = gl.DeleteFramebuffers](GLuint n) { del(1, &n); });
  gl.BindFramebuffer(GL_FRAMEBUFFER, name);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
  if (depth != 0) {
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
  }
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return Error{"framebuffer incomplete (status " + hex(status) + ")"};
  }
  return framebuffer;
}

Result<atmosphere::Image> read_colour(const EngineGl& gl, GLuint framebuffer, int width,
                                      int height) {
  drain_errors(gl);
  std::vector<float> rows(static_cast<size_t>(width) * height * 4);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rows.data());
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return Error{"reading the image back failed: GL error " + hex(error)};
  }
  atmosphere::Image image(width, height);
  for (int y = 0; y < height; ++y) {
    const float* row = &rows[static_cast<size_t>(height - 1 - y) * width * 4];  // GL: bottom up
    for (int x = 0; x < width; ++x) {
      const float* p = row + 4 * x;
      image.at(x, y) = p[3] > 0.0f ? glm::vec4(p[0], p[1], p[2], p[3]) : glm::vec4(0.0f);
    }
  }
  return image;
}

Result<GlObject> make_program(const EngineGl& gl, const std::string& what,
                              const char* vertex_source, const char* fragment_source,
                              const std::vector<std::pair<GLuint, const char*>>& attributes) {
  Result<GlObject> vs = compile(gl, GL_VERTEX_SHADER, vertex_source, what);
  if (!vs) return Error{vs.message()};
  Result<GlObject> fs = compile(gl, GL_FRAGMENT_SHADER, fragment_source, what);
  if (!fs) return Error{fs.message()};
  GlObject program(gl.CreateProgram(), gl.DeleteProgram);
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

Result<GeometryPass> GeometryPass::create(const EngineGl& gl, const DemoScene& scene) {
  GeometryPass pass;
  pass.gl_ = &gl;
  Result<GlObject> program =
      make_program(gl, "geometry pass", kVertexShader, kFragmentShader,
                   {{kPositionAttribute, "a_position"}, {kColourAttribute, "a_colour"}});
  if (!program) return Error{program.message()};
  pass.program_ = std::move(program).value();
  pass.world_to_clip_location_ = gl.GetUniformLocation(pass.program_.get(), "u_world_to_clip");

  std::vector<Vertex> vertices;
  vertices.reserve(scene.triangles.size() * 3);
  for (const SceneTriangle& t : scene.triangles) {
    for (const glm::dvec3& v : t.vertices) {
      vertices.push_back(
          {{static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)},
           {static_cast<float>(t.colour.r), static_cast<float>(t.colour.g),
            static_cast<float>(t.colour.b)}});
    }
  }
  pass.vertex_count_ = static_cast<int>(vertices.size());
  drain_errors(gl);
  GLuint name = 0;
  gl.GenVertexArrays(1, &name);
  pass.vertex_array_ = GlObject(name, [del = gl.DeleteVertexArrays](GLuint n) { del(1, &n); });
  gl.GenBuffers(1, &name);
  pass.buffer_ = GlObject(name, [del = gl.DeleteBuffers](GLuint n) { del(1, &n); });
  gl.BindVertexArray(pass.vertex_array_.get());
  gl.BindBuffer(GL_ARRAY_BUFFER, pass.buffer_.get());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                vertices.data(), GL_STATIC_DRAW);
  gl.VertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         reinterpret_cast<const void*>(offsetof(Vertex, position)));
  gl.VertexAttribPointer(kColourAttribute, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                         reinterpret_cast<const void*>(offsetof(Vertex, colour)));
  gl.EnableVertexAttribArray(kPositionAttribute);
  gl.EnableVertexAttribArray(kColourAttribute);
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return Error{"geometry pass: uploading the scene failed: GL error " + hex(error)};
  }
  return pass;
}

void GeometryPass::draw(const glm::dmat4& world_to_clip) const {
  const EngineGl& gl = *gl_;
  const glm::mat4 m(world_to_clip);
  gl.UseProgram(program_.get());
  gl.UniformMatrix4fv(world_to_clip_location_, 1, GL_FALSE, &m[0][0]);
  gl.BindVertexArray(vertex_array_.get());
  gl.DrawArrays(GL_TRIANGLES, 0, vertex_count_);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

}  // namespace atmosphere_render
