// Saves the GL state the renderer touches and restores it (RAII). The list is
// the one documented in atmosphere/renderer.h; keep the two in step.
#pragma once

#include <array>

#include "gl/gl_api.h"

namespace atmosphere::gl {

class SavedGlState {
 public:
  // Captures the state; `texture_unit` is the unit (0-based) whose 2D-array
  // texture and sampler bindings the renderer changes.
  SavedGlState(const GlApi& gl, int texture_unit);
  ~SavedGlState();
  SavedGlState(const SavedGlState&) = delete;
  SavedGlState& operator=(const SavedGlState&) = delete;

 private:
  const GlApi& gl_;
  GLint texture_unit_;
  GLint program_ = 0;
  GLint vertex_array_ = 0;
  GLint array_buffer_ = 0;
  GLint draw_framebuffer_ = 0;
  GLint read_framebuffer_ = 0;
  std::array<GLint, 4> viewport_{};
  GLint active_texture_ = GL_TEXTURE0;
  GLint texture_2d_array_ = 0;
  GLint sampler_ = 0;
  GLint pixel_unpack_buffer_ = 0;
  std::array<GLint, 8> unpack_{};
  std::array<GLboolean, 4> color_mask_{};
  std::array<GLint, 2> polygon_mode_{};
  std::array<GLboolean, 10> enables_{};
};

// The capabilities the renderer disables while it draws (and SavedGlState
// restores), in the order of SavedGlState::enables_.
inline constexpr std::array<GLenum, 10> kTouchedCapabilities = {
    GL_BLEND,          GL_DEPTH_TEST,       GL_CULL_FACE,          GL_SCISSOR_TEST,
    GL_STENCIL_TEST,   GL_FRAMEBUFFER_SRGB, GL_RASTERIZER_DISCARD, GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_COLOR_LOGIC_OP, GL_MULTISAMPLE};

// The pixel-unpack parameters set for uploads, in the order of unpack_.
inline constexpr std::array<GLenum, 8> kUnpackParameters = {
    GL_UNPACK_ALIGNMENT,   GL_UNPACK_ROW_LENGTH,  GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_IMAGES, GL_UNPACK_SWAP_BYTES,   GL_UNPACK_LSB_FIRST};

// Puts the unpack parameters in the default state for tightly packed uploads
// from client memory (and unbinds any pixel-unpack buffer).
void set_default_unpack_state(const GlApi& gl);

}  // namespace atmosphere::gl
