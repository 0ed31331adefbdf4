// GL entry points the tests call that the library itself does not load (so
// not in gl::GlApi): the rest of the fixed-function state a caller can set,
// renderbuffers and syncs, and the glIs* queries of object names.
#pragma once

#include <GL/glcorearb.h>

#include "atmosphere/gl_loader.h"
#include "atmosphere/result.h"

namespace atmosphere::testing {

#define ATMOSPHERE_GL_TEST_FUNCTIONS(X)                        \
  X(PFNGLSTENCILFUNCSEPARATEPROC, StencilFuncSeparate)         \
  X(PFNGLSTENCILOPSEPARATEPROC, StencilOpSeparate)             \
  X(PFNGLSTENCILMASKSEPARATEPROC, StencilMaskSeparate)         \
  X(PFNGLCLEARSTENCILPROC, ClearStencil)                       \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                           \
  X(PFNGLDEPTHRANGEPROC, DepthRange)                           \
  X(PFNGLCULLFACEPROC, CullFace)                               \
  X(PFNGLFRONTFACEPROC, FrontFace)                             \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                     \
  X(PFNGLBLENDCOLORPROC, BlendColor)                           \
  X(PFNGLLOGICOPPROC, LogicOp)                                 \
  X(PFNGLSAMPLECOVERAGEPROC, SampleCoverage)                   \
  X(PFNGLPROVOKINGVERTEXPROC, ProvokingVertex)                 \
  X(PFNGLPRIMITIVERESTARTINDEXPROC, PrimitiveRestartIndex)     \
  X(PFNGLPOINTSIZEPROC, PointSize)                             \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)               \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)               \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)         \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)         \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLFENCESYNCPROC, FenceSync)                             \
  X(PFNGLDELETESYNCPROC, DeleteSync)                           \
  X(PFNGLISTEXTUREPROC, IsTexture)                             \
  X(PFNGLISBUFFERPROC, IsBuffer)                               \
  X(PFNGLISFRAMEBUFFERPROC, IsFramebuffer)                     \
  X(PFNGLISRENDERBUFFERPROC, IsRenderbuffer)                   \
  X(PFNGLISVERTEXARRAYPROC, IsVertexArray)                     \
  X(PFNGLISSAMPLERPROC, IsSampler)                             \
  X(PFNGLISQUERYPROC, IsQuery)                                 \
  X(PFNGLISPROGRAMPROC, IsProgram)                             \
  X(PFNGLISSHADERPROC, IsShader)                               \
  X(PFNGLISSYNCPROC, IsSync)

struct GlTestFunctions {
#define ATMOSPHERE_GL_TEST_MEMBER(type, name) type name = nullptr;
  ATMOSPHERE_GL_TEST_FUNCTIONS(ATMOSPHERE_GL_TEST_MEMBER)
#undef ATMOSPHERE_GL_TEST_MEMBER

  // All of them, or an error naming the first the loader lacks.
  static Result<GlTestFunctions> load(const GlProcLoader& loader);
};

}  // namespace atmosphere::testing
