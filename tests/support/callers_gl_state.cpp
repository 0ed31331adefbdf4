#include "support/callers_gl_state.h"

#include <cstdlib>

#include "gl/core/gl_program.h"

namespace atmosphere::testing {
namespace {

// The buffers, by role (indices into CallersGlState::buffers).
enum Buffer {
  kArray,
  kElementArray,
  kUniformGeneric,
  kCopyRead,
  kCopyWrite,
  kPack,
  kUnpack,
  kTextureBuffer,
  kUniform0,  // then kUniform0 + 1..3: binding points 0..3
  kBufferCount = kUniform0 + 4,
};

// The textures: three per unit (2D, 3D, 2D array), then these.
constexpr int kCubeMap = 3 * CallersGlState::kUnits;
constexpr int kRectangle = kCubeMap + 1;
constexpr int kFramebufferColour = kCubeMap + 2;
constexpr int kImage = kCubeMap + 3;
constexpr int kTextureCount = kCubeMap + 4;

// The capabilities apply() turns on (all off in a fresh context) and off
// (GL_MULTISAMPLE and GL_DITHER, on in a fresh context).
constexpr GLenum kEnabled[] = {
    GL_BLEND,           GL_CULL_FACE,           GL_DEPTH_TEST,         GL_STENCIL_TEST,
    GL_SCISSOR_TEST,    GL_POLYGON_OFFSET_FILL, GL_COLOR_LOGIC_OP,     GL_FRAMEBUFFER_SRGB,
    GL_DEPTH_CLAMP,     GL_PRIMITIVE_RESTART,   GL_PROGRAM_POINT_SIZE, GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_COVERAGE, GL_CLIP_DISTANCE0};
constexpr GLenum kDisabled[] = {GL_MULTISAMPLE, GL_DITHER};

// Every pack and unpack parameter: the caller's value, and a fresh context's.
struct PixelStore {
  GLenum parameter;
  GLint callers;
  GLint fresh;
};
constexpr PixelStore kPixelStore[] = {
    {GL_PACK_ALIGNMENT, 2, 4},          {GL_PACK_ROW_LENGTH, 5, 0},
    {GL_PACK_IMAGE_HEIGHT, 3, 0},       {GL_PACK_SKIP_ROWS, 1, 0},
    {GL_PACK_SKIP_PIXELS, 2, 0},        {GL_PACK_SKIP_IMAGES, 1, 0},
    {GL_PACK_SWAP_BYTES, GL_TRUE, 0},   {GL_PACK_LSB_FIRST, GL_TRUE, 0},
    {GL_UNPACK_ALIGNMENT, 1, 4},        {GL_UNPACK_ROW_LENGTH, 7, 0},
    {GL_UNPACK_IMAGE_HEIGHT, 4, 0},     {GL_UNPACK_SKIP_ROWS, 2, 0},
    {GL_UNPACK_SKIP_PIXELS, 3, 0},      {GL_UNPACK_SKIP_IMAGES, 1, 0},
    {GL_UNPACK_SWAP_BYTES, GL_TRUE, 0}, {GL_UNPACK_LSB_FIRST, GL_TRUE, 0},
};

}  // namespace

CallersGlState::CallersGlState(const gl::GlApi& gl, const GlTestFunctions& more)
    : gl_(gl), more_(more) {
  textures.resize(kTextureCount);
  samplers.resize(kUnits);
  buffers.resize(kBufferCount);
  framebuffers.resize(2);
  vertex_arrays.resize(1);
  renderbuffers.resize(1);
  gl.GenTextures(kTextureCount, textures.data());
  gl.GenSamplers(kUnits, samplers.data());
  gl.GenBuffers(kBufferCount, buffers.data());
  gl.GenFramebuffers(2, framebuffers.data());
  gl.GenVertexArrays(1, vertex_arrays.data());
  more.GenRenderbuffers(1, renderbuffers.data());
  // Storage where binding alone does not make a usable object.
  for (int b = kUniform0; b < kBufferCount; ++b) {
    gl.BindBuffer(GL_UNIFORM_BUFFER, buffers[b]);
    gl.BufferData(GL_UNIFORM_BUFFER, 1024, nullptr, GL_STATIC_DRAW);
  }
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindTexture(GL_TEXTURE_2D, textures[kFramebufferColour]);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.BindTexture(GL_TEXTURE_2D, textures[kImage]);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, 4, 4, 0, GL_RED, GL_FLOAT, nullptr);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffers[0]);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                          textures[kFramebufferColour], 0);
  more.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
  more.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 8, 8);
  more.BindRenderbuffer(GL_RENDERBUFFER, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffers[1]);
  more.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               renderbuffers[0]);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  const gl::ShaderSource vertex{
      "caller.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", {}, {}};
  const gl::ShaderSource fragment{
      "caller.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", {}, {}};
  Result<GLuint> built = gl::build_program(gl, "caller", vertex, fragment);
  if (!built) std::abort();  // a fixed, valid program
  program = *built;
}

CallersGlState::~CallersGlState() {
  reset();
  const gl::GlApi& gl = gl_;
  gl.DeleteProgram(program);
  gl.DeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
  gl.DeleteSamplers(static_cast<GLsizei>(samplers.size()), samplers.data());
  gl.DeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
  gl.DeleteFramebuffers(static_cast<GLsizei>(framebuffers.size()), framebuffers.data());
  gl.DeleteVertexArrays(static_cast<GLsizei>(vertex_arrays.size()), vertex_arrays.data());
  more_.DeleteRenderbuffers(static_cast<GLsizei>(renderbuffers.size()), renderbuffers.data());
}

void CallersGlState::apply() const {
  const gl::GlApi& gl = gl_;
  const GlTestFunctions& more = more_;
  gl.UseProgram(program);
  gl.BindVertexArray(vertex_arrays[0]);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[kElementArray]);  // (the vertex array's)
  gl.BindBuffer(GL_ARRAY_BUFFER, buffers[kArray]);
  gl.BindBuffer(GL_COPY_READ_BUFFER, buffers[kCopyRead]);
  gl.BindBuffer(GL_COPY_WRITE_BUFFER, buffers[kCopyWrite]);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, buffers[kPack]);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[kUnpack]);
  gl.BindBuffer(GL_TEXTURE_BUFFER, buffers[kTextureBuffer]);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffers[0]);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers[1]);
  more.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);

  for (int unit = 0; unit < kUnits; ++unit) {
    gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    gl.BindTexture(GL_TEXTURE_2D, textures[3 * unit]);
    gl.BindTexture(GL_TEXTURE_3D, textures[3 * unit + 1]);
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, textures[3 * unit + 2]);
    gl.BindSampler(static_cast<GLuint>(unit), samplers[unit]);
  }
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_CUBE_MAP, textures[kCubeMap]);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_RECTANGLE, textures[kRectangle]);
  gl.ActiveTexture(GL_TEXTURE3);  // one of the renderer's units

  GLint alignment = 256;
  gl.GetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
  gl.BindBufferRange(GL_UNIFORM_BUFFER, 0, buffers[kUniform0], alignment, 256);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 1, buffers[kUniform0 + 1]);
  gl.BindBufferRange(GL_UNIFORM_BUFFER, 2, buffers[kUniform0 + 2], 0, 512);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 3, buffers[kUniform0 + 3]);
  gl.BindBuffer(GL_UNIFORM_BUFFER, buffers[kUniformGeneric]);  // after: the above set it too
  if (gl.compute_shaders) {
    gl.BindImageTexture(0, textures[kImage], 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  }

  for (GLenum e : kEnabled) gl.Enable(e);
  for (GLenum e : kDisabled) gl.Disable(e);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  gl.BlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
  more.BlendColor(0.125f, 0.25f, 0.375f, 0.5f);
  gl.DepthFunc(GL_GREATER);
  gl.DepthMask(GL_FALSE);
  more.ClearDepth(0.25);
  more.DepthRange(0.125, 0.875);
  more.StencilFuncSeparate(GL_FRONT, GL_LESS, 3, 0x0F);
  more.StencilFuncSeparate(GL_BACK, GL_GREATER, 5, 0xF0);
  more.StencilOpSeparate(GL_FRONT, GL_INCR, GL_DECR, GL_INVERT);
  more.StencilOpSeparate(GL_BACK, GL_REPLACE, GL_KEEP, GL_ZERO);
  more.StencilMaskSeparate(GL_FRONT, 0x3);
  more.StencilMaskSeparate(GL_BACK, 0xC);
  more.ClearStencil(7);
  gl.Scissor(1, 2, 3, 4);
  gl.Viewport(2, 3, 5, 6);
  more.CullFace(GL_FRONT);
  more.FrontFace(GL_CW);
  gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  more.PolygonOffset(1.5f, 2.0f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  more.LogicOp(GL_XOR);
  more.SampleCoverage(0.5f, GL_TRUE);
  more.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
  more.PrimitiveRestartIndex(65535);
  more.PointSize(3.0f);
  gl.ClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  for (const PixelStore& p : kPixelStore) gl.PixelStorei(p.parameter, p.callers);
}

void CallersGlState::reset() const {
  const gl::GlApi& gl = gl_;
  const GlTestFunctions& more = more_;
  gl.UseProgram(0);
  gl.BindVertexArray(vertex_arrays[0]);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  gl.BindVertexArray(0);
  for (GLenum target : {GL_ARRAY_BUFFER, GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER,
                        GL_PIXEL_PACK_BUFFER, GL_PIXEL_UNPACK_BUFFER, GL_TEXTURE_BUFFER}) {
    gl.BindBuffer(target, 0);
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  more.BindRenderbuffer(GL_RENDERBUFFER, 0);
  for (int unit = 0; unit < kUnits; ++unit) {
    gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    for (GLenum target : {GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_CUBE_MAP,
                          GL_TEXTURE_RECTANGLE}) {
      gl.BindTexture(target, 0);
    }
    gl.BindSampler(static_cast<GLuint>(unit), 0);
  }
  gl.ActiveTexture(GL_TEXTURE0);
  for (GLuint i = 0; i < 4; ++i) gl.BindBufferBase(GL_UNIFORM_BUFFER, i, 0);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  if (gl.compute_shaders) gl.BindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8);
  for (GLenum e : kEnabled) gl.Disable(e);
  for (GLenum e : kDisabled) gl.Enable(e);
  gl.BlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
  gl.BlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
  more.BlendColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  more.ClearDepth(1.0);
  more.DepthRange(0.0, 1.0);
  more.StencilFuncSeparate(GL_FRONT_AND_BACK, GL_ALWAYS, 0, ~0u);
  more.StencilOpSeparate(GL_FRONT_AND_BACK, GL_KEEP, GL_KEEP, GL_KEEP);
  more.StencilMaskSeparate(GL_FRONT_AND_BACK, ~0u);
  more.ClearStencil(0);
  more.CullFace(GL_BACK);
  more.FrontFace(GL_CCW);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  more.PolygonOffset(0.0f, 0.0f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  more.LogicOp(GL_COPY);
  more.SampleCoverage(1.0f, GL_FALSE);
  more.ProvokingVertex(GL_LAST_VERTEX_CONVENTION);
  more.PrimitiveRestartIndex(0);
  more.PointSize(1.0f);
  gl.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  for (const PixelStore& p : kPixelStore) gl.PixelStorei(p.parameter, p.fresh);
  // Scissor box and viewport: a fresh context's are the default framebuffer's
  // size; the tests that reset set their own viewport before drawing.
}

}  // namespace atmosphere::testing
