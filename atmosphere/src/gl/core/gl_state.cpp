#include "gl/core/gl_state.h"

#include <utility>

namespace atmosphere::gl {

GlStateScope::GlStateScope(const GlApi& gl, GlStateDeclaration declaration)
    : gl_(gl), declared_(std::move(declaration)) {
  const GlStateDeclaration& d = declared_;
  if (d.program) gl.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
  if (d.vertex_array) {
    gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array_);
    gl.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer_);
  }
  if (d.framebuffers) {
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer_);
    gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer_);
  }
  if (d.viewport) gl.GetIntegerv(GL_VIEWPORT, viewport_.data());
  if (!d.texture_units.empty()) {
    gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active_texture_);
    for (int unit : d.texture_units) {
      UnitBindings b;
      gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
      gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &b.texture_2d);
      gl.GetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &b.texture_2d_array);
      gl.GetIntegerv(GL_TEXTURE_BINDING_3D, &b.texture_3d);
      gl.GetIntegerv(GL_SAMPLER_BINDING, &b.sampler);
      units_.push_back(b);
    }
    gl.ActiveTexture(static_cast<GLenum>(active_texture_));
  }
  if (d.uniform_binding_count > 0) {
    gl.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniform_buffer_);
    for (int i = 0; i < d.uniform_binding_count; ++i) {
      const auto index = static_cast<GLuint>(d.uniform_binding_first + i);
      UniformBinding b;
      gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, index, &b.buffer);
      gl.GetInteger64i_v(GL_UNIFORM_BUFFER_START, index, &b.start);
      gl.GetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, index, &b.size);
      uniform_bindings_.push_back(b);
    }
  }
  if (d.unpack) {
    gl.GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &pixel_unpack_buffer_);
    for (size_t i = 0; i < kUnpackParameters.size(); ++i) {
      gl.GetIntegerv(kUnpackParameters[i], &unpack_[i]);
    }
  }
  if (d.pack) {
    gl.GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pixel_pack_buffer_);
    for (size_t i = 0; i < kPackParameters.size(); ++i) {
      gl.GetIntegerv(kPackParameters[i], &pack_[i]);
    }
  }
  if (d.image_unit >= 0) {
    const auto unit = static_cast<GLuint>(d.image_unit);
    const GLenum names[] = {GL_IMAGE_BINDING_NAME,    GL_IMAGE_BINDING_LEVEL,
                            GL_IMAGE_BINDING_LAYERED, GL_IMAGE_BINDING_LAYER,
                            GL_IMAGE_BINDING_ACCESS,  GL_IMAGE_BINDING_FORMAT};
    for (size_t i = 0; i < image_.size(); ++i) gl.GetIntegeri_v(names[i], unit, &image_[i]);
  }
  if (d.raster) {
    gl.GetBooleanv(GL_COLOR_WRITEMASK, colour_mask_.data());
    // Core profiles keep one polygon mode for both faces; the query returns two
    // values on some implementations, hence the array.
    gl.GetIntegerv(GL_POLYGON_MODE, polygon_mode_.data());
    gl.GetIntegerv(GL_PROVOKING_VERTEX, &provoking_vertex_);
    for (size_t i = 0; i < kRasterCapabilities.size(); ++i) {
      enables_[i] = gl.IsEnabled(kRasterCapabilities[i]);
    }
  }
  if (d.depth) {
    gl.GetIntegerv(GL_DEPTH_FUNC, &depth_func_);
    gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask_);
  }
  if (d.blend) {
    gl.GetIntegerv(GL_BLEND_SRC_RGB, &blend_[0]);
    gl.GetIntegerv(GL_BLEND_DST_RGB, &blend_[1]);
    gl.GetIntegerv(GL_BLEND_SRC_ALPHA, &blend_[2]);
    gl.GetIntegerv(GL_BLEND_DST_ALPHA, &blend_[3]);
    gl.GetIntegerv(GL_BLEND_EQUATION_RGB, &blend_[4]);
    gl.GetIntegerv(GL_BLEND_EQUATION_ALPHA, &blend_[5]);
  }
}

GlStateScope::~GlStateScope() {
  const GlApi& gl = gl_;
  const GlStateDeclaration& d = declared_;
  if (d.program) gl.UseProgram(static_cast<GLuint>(program_));
  if (d.vertex_array) {
    gl.BindVertexArray(static_cast<GLuint>(vertex_array_));
    gl.BindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer_));
  }
  if (d.framebuffers) {
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_framebuffer_));
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_framebuffer_));
  }
  if (d.viewport) gl.Viewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  for (size_t i = 0; i < units_.size(); ++i) {
    const auto unit = static_cast<GLuint>(d.texture_units[i]);
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(units_[i].texture_2d));
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, static_cast<GLuint>(units_[i].texture_2d_array));
    gl.BindTexture(GL_TEXTURE_3D, static_cast<GLuint>(units_[i].texture_3d));
    gl.BindSampler(unit, static_cast<GLuint>(units_[i].sampler));
  }
  if (!units_.empty()) gl.ActiveTexture(static_cast<GLenum>(active_texture_));
  for (size_t i = 0; i < uniform_bindings_.size(); ++i) {
    const auto index = static_cast<GLuint>(d.uniform_binding_first + static_cast<int>(i));
    const UniformBinding& b = uniform_bindings_[i];
    // A binding made with glBindBufferBase reports size 0.
    if (b.buffer != 0 && b.size > 0) {
      gl.BindBufferRange(GL_UNIFORM_BUFFER, index, static_cast<GLuint>(b.buffer),
                         static_cast<GLintptr>(b.start), static_cast<GLsizeiptr>(b.size));
    } else {
      gl.BindBufferBase(GL_UNIFORM_BUFFER, index, static_cast<GLuint>(b.buffer));
    }
  }
  if (d.uniform_binding_count > 0) {
    gl.BindBuffer(GL_UNIFORM_BUFFER, static_cast<GLuint>(uniform_buffer_));
  }
  if (d.unpack) {
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(pixel_unpack_buffer_));
    for (size_t i = 0; i < kUnpackParameters.size(); ++i) {
      gl.PixelStorei(kUnpackParameters[i], unpack_[i]);
    }
  }
  if (d.pack) {
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(pixel_pack_buffer_));
    for (size_t i = 0; i < kPackParameters.size(); ++i) {
      gl.PixelStorei(kPackParameters[i], pack_[i]);
    }
  }
  if (d.image_unit >= 0) {
    gl.BindImageTexture(static_cast<GLuint>(d.image_unit), static_cast<GLuint>(image_[0]),
                        image_[1], static_cast<GLboolean>(image_[2] != 0), image_[3],
                        static_cast<GLenum>(image_[4]), static_cast<GLenum>(image_[5]));
  }
  if (d.raster) {
    gl.ColorMask(colour_mask_[0], colour_mask_[1], colour_mask_[2], colour_mask_[3]);
    gl.PolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygon_mode_[0]));
    gl.ProvokingVertex(static_cast<GLenum>(provoking_vertex_));
    for (size_t i = 0; i < kRasterCapabilities.size(); ++i) {
      if (enables_[i]) {
        gl.Enable(kRasterCapabilities[i]);
      } else {
        gl.Disable(kRasterCapabilities[i]);
      }
    }
  }
  if (d.depth) {
    gl.DepthFunc(static_cast<GLenum>(depth_func_));
    gl.DepthMask(depth_mask_);
  }
  if (d.blend) {
    gl.BlendFuncSeparate(static_cast<GLenum>(blend_[0]), static_cast<GLenum>(blend_[1]),
                         static_cast<GLenum>(blend_[2]), static_cast<GLenum>(blend_[3]));
    gl.BlendEquationSeparate(static_cast<GLenum>(blend_[4]), static_cast<GLenum>(blend_[5]));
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

void set_default_pack_state(const GlApi& gl) {
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
  gl.PixelStorei(GL_PACK_SKIP_PIXELS, 0);
  gl.PixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
  gl.PixelStorei(GL_PACK_SKIP_IMAGES, 0);
  gl.PixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
  gl.PixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
}

void set_plain_raster_state(const GlApi& gl) {
  for (GLenum capability : kRasterCapabilities) gl.Disable(capability);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.ProvokingVertex(GL_LAST_VERTEX_CONVENTION);
}

}  // namespace atmosphere::gl
