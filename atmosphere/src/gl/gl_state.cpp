#include "gl/gl_state.h"

namespace atmosphere::gl {

SavedGlState::SavedGlState(const GlApi& gl, int texture_unit)
    : gl_(gl), texture_unit_(static_cast<GLint>(texture_unit)) {
  gl.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
  gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array_);
  gl.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer_);
  gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer_);
  gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer_);
  gl.GetIntegerv(GL_VIEWPORT, viewport_.data());
  gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active_texture_);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + texture_unit_));
  gl.GetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &texture_2d_array_);
  gl.GetIntegerv(GL_SAMPLER_BINDING, &sampler_);
  gl.ActiveTexture(static_cast<GLenum>(active_texture_));
  gl.GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &pixel_unpack_buffer_);
  for (size_t i = 0; i < kUnpackParameters.size(); ++i) {
    gl.GetIntegerv(kUnpackParameters[i], &unpack_[i]);
  }
  gl.GetBooleanv(GL_COLOR_WRITEMASK, color_mask_.data());
  // Core profiles keep one polygon mode for both faces; the query returns two
  // values on some implementations, hence the array.
  gl.GetIntegerv(GL_POLYGON_MODE, polygon_mode_.data());
  for (size_t i = 0; i < kTouchedCapabilities.size(); ++i) {
    enables_[i] = gl.IsEnabled(kTouchedCapabilities[i]);
  }
}

SavedGlState::~SavedGlState() {
  const GlApi& gl = gl_;
  gl.UseProgram(static_cast<GLuint>(program_));
  gl.BindVertexArray(static_cast<GLuint>(vertex_array_));
  gl.BindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer_));
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_framebuffer_));
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_framebuffer_));
  gl.Viewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + texture_unit_));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, static_cast<GLuint>(texture_2d_array_));
  gl.BindSampler(static_cast<GLuint>(texture_unit_), static_cast<GLuint>(sampler_));
  gl.ActiveTexture(static_cast<GLenum>(active_texture_));
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(pixel_unpack_buffer_));
  for (size_t i = 0; i < kUnpackParameters.size(); ++i) {
    gl.PixelStorei(kUnpackParameters[i], unpack_[i]);
  }
  gl.ColorMask(color_mask_[0], color_mask_[1], color_mask_[2], color_mask_[3]);
  gl.PolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygon_mode_[0]));
  for (size_t i = 0; i < kTouchedCapabilities.size(); ++i) {
    if (enables_[i]) {
      gl.Enable(kTouchedCapabilities[i]);
    } else {
      gl.Disable(kTouchedCapabilities[i]);
    }
  }
}

void set_default_unpack_state(const GlApi& gl) {
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  gl.PixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  gl.PixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

}  // namespace atmosphere::gl
