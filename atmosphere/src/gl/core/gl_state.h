// Saves the GL state a pass declares it changes, and restores it (RAII). Each
// pass of the renderer declares its own list (atmosphere/renderer.h documents
// them, pass by pass); keep the two in step.
#pragma once

#include <array>
#include <vector>

#include "gl/core/gl_api.h"

namespace atmosphere::gl {

// The capabilities a drawing pass sets (disables, but for the pass's own depth
// test and blending) and restores: all that change which fragments are
// written or the values written. GL_POLYGON_OFFSET_FILL would move the sky
// off the far plane; a clip distance enabled that the vertex shader does not
// write clips by an undefined value.
inline constexpr std::array<GLenum, 19> kRasterCapabilities = {
    GL_BLEND,          GL_DEPTH_TEST,       GL_CULL_FACE,           GL_SCISSOR_TEST,
    GL_STENCIL_TEST,   GL_FRAMEBUFFER_SRGB, GL_RASTERIZER_DISCARD,  GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_COLOR_LOGIC_OP, GL_MULTISAMPLE,      GL_POLYGON_OFFSET_FILL, GL_CLIP_DISTANCE0,
    GL_CLIP_DISTANCE1, GL_CLIP_DISTANCE2,   GL_CLIP_DISTANCE3,      GL_CLIP_DISTANCE4,
    GL_CLIP_DISTANCE5, GL_CLIP_DISTANCE6,   GL_CLIP_DISTANCE7};

// The pixel-unpack parameters set for uploads.
inline constexpr std::array<GLenum, 8> kUnpackParameters = {
    GL_UNPACK_ALIGNMENT,   GL_UNPACK_ROW_LENGTH,  GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_IMAGES, GL_UNPACK_SWAP_BYTES,   GL_UNPACK_LSB_FIRST};

// The pixel-pack parameters set for readbacks: all of them (a caller's
// GL_PACK_SKIP_IMAGES makes glGetTexImage of an array texture write past the
// end of a tightly sized buffer; GL_PACK_SWAP_BYTES swaps a float's bytes).
inline constexpr std::array<GLenum, 8> kPackParameters = {
    GL_PACK_ALIGNMENT,   GL_PACK_ROW_LENGTH,  GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_IMAGES, GL_PACK_SWAP_BYTES,   GL_PACK_LSB_FIRST};

// What a pass changes.
struct GlStateDeclaration {
  bool program = false;       // the current program
  bool vertex_array = false;  // the vertex array and GL_ARRAY_BUFFER bindings
  bool framebuffers = false;  // the draw and read framebuffer bindings
  bool viewport = false;
  // The texture units (0-based) whose GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY and
  // GL_TEXTURE_3D bindings and sampler binding it changes (and then the active texture unit).
  std::vector<int> texture_units;
  // Indexed GL_UNIFORM_BUFFER binding points [first, first + count) (buffer,
  // offset, size) and the generic GL_UNIFORM_BUFFER binding.
  int uniform_binding_first = 0;
  int uniform_binding_count = 0;
  bool unpack = false;  // kUnpackParameters and GL_PIXEL_UNPACK_BUFFER
  bool pack = false;    // kPackParameters and GL_PIXEL_PACK_BUFFER
  // An image unit (>= 0; the context must have GlApi::compute_shaders) whose
  // binding it changes (texture, level, layered, layer, access, format).
  int image_unit = -1;
  // kRasterCapabilities, the colour write mask, the polygon mode, the provoking
  // vertex (llvmpipe interpolates from it: a caller's GL_FIRST_VERTEX_CONVENTION
  // changes the sky in its last bits).
  bool raster = false;
  bool depth = false;  // glDepthFunc and glDepthMask
  bool blend = false;  // glBlendFuncSeparate and glBlendEquationSeparate
};

class GlStateScope {
 public:
  GlStateScope(const GlApi& gl, GlStateDeclaration declaration);
  ~GlStateScope();
  GlStateScope(const GlStateScope&) = delete;
  GlStateScope& operator=(const GlStateScope&) = delete;

 private:
  struct UnitBindings {
    GLint texture_2d = 0;
    GLint texture_2d_array = 0;
    GLint texture_3d = 0;
    GLint sampler = 0;
  };
  struct UniformBinding {
    GLint buffer = 0;
    GLint64 start = 0;
    GLint64 size = 0;
  };
  const GlApi& gl_;
  GlStateDeclaration declared_;
  GLint program_ = 0;
  GLint vertex_array_ = 0;
  GLint array_buffer_ = 0;
  GLint draw_framebuffer_ = 0;
  GLint read_framebuffer_ = 0;
  std::array<GLint, 4> viewport_{};
  GLint active_texture_ = GL_TEXTURE0;
  std::vector<UnitBindings> units_;
  GLint uniform_buffer_ = 0;
  std::vector<UniformBinding> uniform_bindings_;
  GLint pixel_unpack_buffer_ = 0;
  std::array<GLint, kUnpackParameters.size()> unpack_{};
  GLint pixel_pack_buffer_ = 0;
  std::array<GLint, kPackParameters.size()> pack_{};
  // name, level, layered, layer, access, format
  std::array<GLint, 6> image_{};
  std::array<GLboolean, 4> colour_mask_{};
  std::array<GLint, 2> polygon_mode_{};
  GLint provoking_vertex_ = GL_LAST_VERTEX_CONVENTION;
  std::array<GLboolean, kRasterCapabilities.size()> enables_{};
  GLint depth_func_ = GL_LESS;
  GLboolean depth_mask_ = GL_TRUE;
  std::array<GLint, 6> blend_{};  // src rgb, dst rgb, src alpha, dst alpha, eq rgb, eq alpha
};

// Puts the unpack parameters in the default state for tightly packed uploads
// from client memory (and unbinds any pixel-unpack buffer).
void set_default_unpack_state(const GlApi& gl);

// Puts the pack parameters in the default state for tightly packed readbacks
// into client memory (and unbinds any pixel-pack buffer).
void set_default_pack_state(const GlApi& gl);

// Disables kRasterCapabilities and sets a full colour mask, filled polygons
// and the default provoking vertex (the last):
// the state in which a pass writes exactly the values its shader outputs.
void set_plain_raster_state(const GlApi& gl);

}  // namespace atmosphere::gl
