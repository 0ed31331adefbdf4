// The OpenGL entry points the renderer uses, loaded per renderer from the
// caller's getProcAddress-style loader (no globals, no GL library linked). Private
// header: it includes <GL/glcorearb.h> for the types and enums only.
#pragma once

#include <GL/glcorearb.h>

#include <string>

#include "atmosphere/gl_loader.h"
#include "atmosphere/result.h"

namespace atmosphere::gl {

// OpenGL 1.1 entry points have no PFN typedefs in glcorearb.h.
typedef void(APIENTRYP GlGenTexturesProc)(GLsizei n, GLuint* textures);
typedef void(APIENTRYP GlBindTextureProc)(GLenum target, GLuint texture);
typedef void(APIENTRYP GlDeleteTexturesProc)(GLsizei n, const GLuint* textures);
typedef void(APIENTRYP GlDrawArraysProc)(GLenum mode, GLint first, GLsizei count);

// X(type, Name): the member `Name` holds the entry point "glName".
#define ATMOSPHERE_GL_FUNCTIONS(X)                             \
  X(PFNGLGETSTRINGPROC, GetString)                             \
  X(PFNGLGETSTRINGIPROC, GetStringi)                           \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                         \
  X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                     \
  X(PFNGLGETBOOLEANVPROC, GetBooleanv)                         \
  X(PFNGLGETFLOATVPROC, GetFloatv)                             \
  X(PFNGLGETERRORPROC, GetError)                               \
  X(PFNGLISENABLEDPROC, IsEnabled)                             \
  X(PFNGLENABLEPROC, Enable)                                   \
  X(PFNGLDISABLEPROC, Disable)                                 \
  X(PFNGLVIEWPORTPROC, Viewport)                               \
  X(PFNGLSCISSORPROC, Scissor)                                 \
  X(PFNGLCOLORMASKPROC, ColorMask)                             \
  X(PFNGLPOLYGONMODEPROC, PolygonMode)                         \
  X(PFNGLPROVOKINGVERTEXPROC, ProvokingVertex)                 \
  X(PFNGLCLEARCOLORPROC, ClearColor)                           \
  X(PFNGLCLEARPROC, Clear)                                     \
  X(PFNGLFINISHPROC, Finish)                                   \
  X(PFNGLFLUSHPROC, Flush)                                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                       \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
  X(PFNGLDELETESHADERPROC, DeleteShader)                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                       \
  X(PFNGLDETACHSHADERPROC, DetachShader)                       \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)             \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)           \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                             \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                             \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                             \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                             \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                             \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                           \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                           \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                           \
  X(PFNGLUNIFORM1IVPROC, Uniform1iv)                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                 \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                 \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)           \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                           \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                           \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                     \
  X(GlGenTexturesProc, GenTextures)                            \
  X(GlBindTextureProc, BindTexture)                            \
  X(GlDeleteTexturesProc, DeleteTextures)                      \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                           \
  X(PFNGLTEXIMAGE3DPROC, TexImage3D)                           \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                     \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                     \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                         \
  X(PFNGLGENSAMPLERSPROC, GenSamplers)                         \
  X(PFNGLBINDSAMPLERPROC, BindSampler)                         \
  X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)                   \
  X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)             \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                 \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                 \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)           \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)       \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)   \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                         \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                           \
  X(PFNGLREADPIXELSPROC, ReadPixels)                           \
  X(GlDrawArraysProc, DrawArrays)                              \
  X(PFNGLGENQUERIESPROC, GenQueries)                           \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                     \
  X(PFNGLBEGINQUERYPROC, BeginQuery)                           \
  X(PFNGLENDQUERYPROC, EndQuery)                               \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)         \
  X(PFNGLBUFFERDATAPROC, BufferData)                           \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                     \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                   \
  X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)                 \
  X(PFNGLGETINTEGER64I_VPROC, GetInteger64i_v)                 \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex)       \
  X(PFNGLUNIFORMBLOCKBINDINGPROC, UniformBlockBinding)         \
  X(PFNGLGETACTIVEUNIFORMBLOCKIVPROC, GetActiveUniformBlockiv) \
  X(PFNGLGETUNIFORMINDICESPROC, GetUniformIndices)             \
  X(PFNGLGETACTIVEUNIFORMSIVPROC, GetActiveUniformsiv)         \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)             \
  X(PFNGLBLENDEQUATIONSEPARATEPROC, BlendEquationSeparate)     \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                             \
  X(PFNGLDEPTHMASKPROC, DepthMask)                             \
  X(PFNGLSAMPLERPARAMETERFPROC, SamplerParameterf)             \
  X(PFNGLTEXSUBIMAGE3DPROC, TexSubImage3D)                     \
  X(PFNGLFRAMEBUFFERTEXTURELAYERPROC, FramebufferTextureLayer) \
  X(PFNGLGETTEXIMAGEPROC, GetTexImage)

// Entry points beyond OpenGL 3.3, loaded where the loader has them (null
// otherwise): compute shaders and image stores (OpenGL 4.3), for the GPU
// table builds' compute path (GlApi::compute_shaders says whether it can run).
#define ATMOSPHERE_GL_OPTIONAL_FUNCTIONS(X)    \
  X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute) \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)     \
  X(PFNGLBINDIMAGETEXTUREPROC, BindImageTexture)

// One renderer's table of GL entry points. Function pointers are valid for the
// context (or share group) that was current when the table was loaded.
struct GlApi {
#define ATMOSPHERE_GL_MEMBER(type, name) type name = nullptr;
  ATMOSPHERE_GL_FUNCTIONS(ATMOSPHERE_GL_MEMBER)
  ATMOSPHERE_GL_OPTIONAL_FUNCTIONS(ATMOSPHERE_GL_MEMBER)
#undef ATMOSPHERE_GL_MEMBER

  int major_version = 0;
  int minor_version = 0;
  bool core_profile = false;
  // Whether the context runs compute shaders with image stores: OpenGL 4.3 or
  // newer, and the loader provides ATMOSPHERE_GL_OPTIONAL_FUNCTIONS.
  bool compute_shaders = false;
  std::string version_string;
  std::string renderer_string;

  // Loads every entry point (an error names the first one the loader lacks) and
  // checks that the current context is OpenGL 3.3 or newer with GLSL 3.30
  // (a clear error otherwise). `who` names the caller in messages.
  static Result<GlApi> load(const GlProcLoader& loader, const char* who = "atmosphere");
};

// The name of a GL error code ("GL_INVALID_OPERATION"), for messages.
const char* gl_error_name(GLenum error);

// Drains glGetError; returns an error naming `what` if any was pending.
Status check_gl_errors(const GlApi& gl, const std::string& what);

}  // namespace atmosphere::gl
