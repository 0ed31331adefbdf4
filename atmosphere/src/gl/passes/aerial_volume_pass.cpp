#include "gl/passes/aerial_volume_pass.h"

#include <string>

namespace atmosphere::gl {

Result<AerialVolume> AerialVolume::create(const GlApi& gl, const PassBindings& bindings,
                                          const PassVariant& variant, int width, int height,
                                          int depth) {
  Result<GlName> program =
      build_full_screen_program(gl, "aerial_volume.frag.glsl", variant, bindings,
                                {{"u_transmittance", bindings.texture_unit}});
  if (!program) return Error{program.message()};
  GLint max_size = 0;
  gl.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  if (width > max_size || height > max_size || depth > max_size) {
    return Error{"atmosphere renderer: the aerial-perspective volume (" + std::to_string(width) +
                 "x" + std::to_string(height) + "x" + std::to_string(depth) +
                 ") exceeds this context's GL_MAX_3D_TEXTURE_SIZE " + std::to_string(max_size)};
  }
  AerialVolume volume;
  volume.gl_ = &gl;
  volume.bindings_ = bindings;
  volume.variant_ = variant;
  volume.width_ = width;
  volume.height_ = height;
  volume.depth_ = depth;
  volume.program_ = std::move(program).value();
  volume.inscatter_ = make_texture(gl);
  volume.transmittance_ = make_texture(gl);
  volume.framebuffer_ = make_framebuffer(gl);
  volume.sampler_ = make_linear_clamp_sampler(gl);
  GlStateDeclaration declared;
  declared.texture_units = {bindings.texture_unit + 2};
  declared.framebuffers = true;
  // The storage is allocated without data, but a caller's pixel unpack buffer
  // would be read from: it is unbound (and restored) for the allocation.
  declared.unpack = true;
  GlStateScope scope(gl, declared);
  set_default_unpack_state(gl);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + bindings.texture_unit + 2));
  for (const GlName* texture : {&volume.inscatter_, &volume.transmittance_}) {
    gl.BindTexture(GL_TEXTURE_3D, texture->get());
    gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_BASE_LEVEL, 0);
    gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32F, width, height, depth, 0, GL_RGBA, GL_FLOAT,
                  nullptr);
  }
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, volume.framebuffer_.get());
  gl.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, volume.inscatter_.get(), 0,
                             0);
  gl.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, volume.transmittance_.get(),
                             0, 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(2, buffers);
  const GLenum status = gl.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return Error{
        "atmosphere renderer: the aerial-perspective volume's framebuffer is incomplete "
        "(status " +
        std::to_string(status) + ")"};
  }
  if (Status s = check_gl_errors(gl, "creating the aerial-perspective volume"); !s) {
    return Error{s.message()};
  }
  return volume;
}

void AerialVolume::build(const GpuAtmosphere& atmosphere, shader::ViewParameters view,
                         GLuint vertex_array) const {
  const GlApi& gl = *gl_;
  GlStateScope scope(gl, full_screen_pass_state(bindings_, {bindings_.texture_unit}, false));
  begin_full_screen_pass(gl, framebuffer_.get(), {0, 0, width_, height_}, program_.get(),
                         vertex_array);
  atmosphere.bind();
  for (int k = 0; k < depth_; ++k) {
    view.aerial_volume_slice = k;
    atmosphere.upload_view(view);
    gl.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, inscatter_.get(), 0, k);
    gl.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, transmittance_.get(), 0,
                               k);
    draw_full_screen_triangle(gl);
  }
}

void AerialVolume::bind(int unit) const {
  const GlApi& gl = *gl_;
  for (int i = 0; i < 2; ++i) {
    gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit + i));
    gl.BindTexture(GL_TEXTURE_3D, (i == 0 ? inscatter_ : transmittance_).get());
    gl.BindSampler(static_cast<GLuint>(unit + i), sampler_.get());
  }
}

}  // namespace atmosphere::gl
