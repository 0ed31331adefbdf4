// The GPU backend's (and atmosphere-demo's) own OpenGL, as an engine has it: its own function table
// loaded through the context's loader (the library loads its own; neither sees
// the other's), its framebuffers, textures and a tiny geometry pass. Everything
// here is the tool's, not the library's: it uses only the public GL headers.
#pragma once

#include <GL/glcorearb.h>

#include <functional>
#include <glm/mat4x4.hpp>
#include <string>
#include <utility>
#include <vector>

#include "atmosphere/gl_loader.h"
#include "atmosphere/image.h"
#include "atmosphere/result.h"
#include "demo_scene.h"

namespace atmosphere_render {

// The entry points the tool calls (OpenGL 3.3 core).
#define ATMOSPHERE_RENDER_GL_FUNCTIONS(X)                      \
  X(PFNGLGETERRORPROC, GetError)                               \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                         \
  X(PFNGLGETSTRINGIPROC, GetStringi)                           \
  X(PFNGLENABLEPROC, Enable)                                   \
  X(PFNGLDISABLEPROC, Disable)                                 \
  X(PFNGLVIEWPORTPROC, Viewport)                               \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                     \
  X(PFNGLCOLORMASKPROC, ColorMask)                             \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                             \
  X(PFNGLDEPTHMASKPROC, DepthMask)                             \
  X(PFNGLGENTEXTURESPROC, GenTextures)                         \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                   \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                         \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                           \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                     \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                 \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)           \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                 \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)       \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)   \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                         \
  X(PFNGLREADPIXELSPROC, ReadPixels)                           \
  X(PFNGLCREATESHADERPROC, CreateShader)                       \
  X(PFNGLDELETESHADERPROC, DeleteShader)                       \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                       \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)           \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)             \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)           \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)               \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                             \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                             \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                     \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                 \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)           \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                 \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                           \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                     \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                           \
  X(PFNGLBUFFERDATAPROC, BufferData)                           \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)         \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)

struct EngineGl {
#define ATMOSPHERE_RENDER_GL_MEMBER(type, name) type name = nullptr;
  ATMOSPHERE_RENDER_GL_FUNCTIONS(ATMOSPHERE_RENDER_GL_MEMBER)
#undef ATMOSPHERE_RENDER_GL_MEMBER
  // glClipControl where the context has it (OpenGL 4.5 or GL_ARB_clip_control),
  // else null: reversed Z needs it.
  PFNGLCLIPCONTROLPROC ClipControl = nullptr;

  // Loads through `loader`, with the context current; names a missing function.
  static atmosphere::Result<EngineGl> load(const atmosphere::GlProcLoader& loader);
};

// A GL object name that deletes itself.
class GlObject {
 public:
  GlObject() = default;
  GlObject(GLuint name, std::function<void(GLuint)> deleter)
      : name_(name), deleter_(std::move(deleter)) {}
  GlObject(GlObject&& other) noexcept { *this = std::move(other); }
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = other.name_;
      deleter_ = std::move(other.deleter_);
      other.name_ = 0;
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  ~GlObject() { reset(); }
  GLuint get() const { return name_; }

 private:
  void reset() {
    if (name_ != 0 && deleter_) deleter_(name_);
    name_ = 0;
  }
  GLuint name_ = 0;
  std::function<void(GLuint)> deleter_;
};

// A width x height texture (nearest filtering, clamped), e.g. GL_RGBA32F /
// GL_RGBA, GL_R32F / GL_RED, GL_DEPTH_COMPONENT32F / GL_DEPTH_COMPONENT.
atmosphere::Result<GlObject> make_texture(const EngineGl& gl, GLenum internal_format, GLenum format,
                                          int width, int height);
// A framebuffer with `colour` as its one colour attachment (and draw and read
// buffer) and `depth` (0: none) as its depth attachment; checked complete.
atmosphere::Result<GlObject> make_framebuffer(const EngineGl& gl, GLuint colour, GLuint depth);
// The colour attachment of `framebuffer` as floats, rows from the top. Pixels
// with alpha 0 (no view ray) are made black, as every backend leaves them.
atmosphere::Result<atmosphere::Image> read_colour(const EngineGl& gl, GLuint framebuffer, int width,
                                                  int height);

// A program of a vertex and a fragment shader (GLSL sources), with the given
// attribute locations bound before it links; errors name `what` and carry the
// compiler's or linker's log.
atmosphere::Result<GlObject> make_program(
    const EngineGl& gl, const std::string& what, const char* vertex_source,
    const char* fragment_source,
    const std::vector<std::pair<GLuint, const char*>>& attributes = {});

// The geometry pass: the demo scene's triangles in one vertex buffer, drawn flat
// with their colours (linear sRGB, cd m^-2, alpha 1) through a world -> clip
// matrix, with the current depth test and framebuffer.
class GeometryPass {
 public:
  static atmosphere::Result<GeometryPass> create(const EngineGl& gl, const DemoScene& scene);
  void draw(const glm::dmat4& world_to_clip) const;
  int vertex_count() const { return vertex_count_; }

 private:
  const EngineGl* gl_ = nullptr;
  GlObject program_;
  GlObject vertex_array_;
  GlObject buffer_;
  GLint world_to_clip_location_ = -1;
  int vertex_count_ = 0;
};

}  // namespace atmosphere_render
