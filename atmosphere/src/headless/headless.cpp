// OSMesa context, offscreen framebuffer, float readback and the one-call render.
#include "atmosphere/headless.h"

#include <GL/osmesa.h>

#include <array>
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

#include "gl/core/gl_api.h"
#include "gl/core/gl_state.h"

namespace atmosphere {

// --- HeadlessContext -------------------------------------------------------------

struct HeadlessContext::Impl {
  OSMesaContext context = nullptr;
  // OSMesa makes a context current together with a client-memory colour buffer;
  // everything is drawn into framebuffer objects, so a tiny one suffices.
  std::array<unsigned char, 4 * 4 * 4> buffer{};
  std::string description;

  ~Impl() {
    if (context != nullptr) OSMesaDestroyContext(context);
  }
};

namespace {

void* osmesa_loader(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace

HeadlessContext::HeadlessContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HeadlessContext::HeadlessContext(HeadlessContext&&) noexcept = default;
HeadlessContext& HeadlessContext::operator=(HeadlessContext&&) noexcept = default;
HeadlessContext::~HeadlessContext() = default;

Result<HeadlessContext> HeadlessContext::create(int major_version, int minor_version) {
  if (major_version < 3 || (major_version == 3 && minor_version < 3)) {
    return Error{"atmosphere headless: OpenGL " + std::to_string(major_version) + "." +
                 std::to_string(minor_version) +
                 " was requested; the renderer needs a 3.3 core profile or newer"};
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            major_version,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            minor_version,
                            0};
  auto impl = std::make_unique<Impl>();
  impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl->context == nullptr) {
    return Error{"atmosphere headless: OSMesaCreateContextAttribs could not create an OpenGL " +
                 std::to_string(major_version) + "." + std::to_string(minor_version) +
                 " core-profile context (is Mesa's OSMesa with llvmpipe installed? Debian: "
                 "libosmesa6)"};
  }
  HeadlessContext context(std::move(impl));
  if (Status s = context.make_current(); !s) return Error{s.message()};
  const auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(OSMesaGetProcAddress("glGetString"));
  if (get_string == nullptr) {
    return Error{"atmosphere headless: OSMesaGetProcAddress does not provide glGetString"};
  }
  const auto* version = reinterpret_cast<const char*>(get_string(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(get_string(GL_RENDERER));
  context.impl_->description = std::string(version != nullptr ? version : "?") + ", " +
                               (renderer != nullptr ? renderer : "?");
  return context;
}

Status HeadlessContext::make_current() {
  if (!impl_ || impl_->context == nullptr) {
    return Error{"atmosphere headless: the context was moved from"};
  }
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    return Error{"atmosphere headless: OSMesaMakeCurrent failed"};
  }
  return {};
}

GlProcLoader HeadlessContext::loader() const { return &osmesa_loader; }

std::string HeadlessContext::description() const { return impl_ ? impl_->description : ""; }

// --- OffscreenTarget -------------------------------------------------------------

struct OffscreenTarget::Impl {
  gl::GlApi gl;
  GLuint framebuffer = 0;
  GLuint texture = 0;
  int width = 0;
  int height = 0;
  Format format = Format::kRgba32f;

  ~Impl() {
    if (framebuffer != 0) gl.DeleteFramebuffers(1, &framebuffer);
    if (texture != 0) gl.DeleteTextures(1, &texture);
  }
};

OffscreenTarget::OffscreenTarget(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OffscreenTarget::OffscreenTarget(OffscreenTarget&&) noexcept = default;
OffscreenTarget& OffscreenTarget::operator=(OffscreenTarget&&) noexcept = default;
OffscreenTarget::~OffscreenTarget() = default;

Result<OffscreenTarget> OffscreenTarget::create(const GlProcLoader& loader, int width, int height,
                                                Format format) {
  Result<gl::GlApi> api = gl::GlApi::load(loader, "atmosphere headless");
  if (!api) return Error{api.message()};
  auto impl = std::make_unique<Impl>();
  impl->gl = *api;
  const gl::GlApi& gl = impl->gl;
  GLint max_size = 0;
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width < 1 || height < 1 || width > max_size || height > max_size) {
    return Error{"atmosphere headless: offscreen target size " + std::to_string(width) + "x" +
                 std::to_string(height) + " is outside 1.." + std::to_string(max_size)};
  }
  impl->width = width;
  impl->height = height;
  impl->format = format;

  GLint old_texture = 0;
  GLint old_draw = 0;
  GLint old_read = 0;
  GLint old_unpack = 0;
  gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &old_texture);
  gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &old_draw);
  gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &old_read);
  gl.GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &old_unpack);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);

  gl.GenTextures(1, &impl->texture);
  gl.BindTexture(GL_TEXTURE_2D, impl->texture);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (format == Format::kRgba32f) {
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  } else {
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  }
  gl.GenFramebuffers(1, &impl->framebuffer);
  gl.BindFramebuffer(GL_FRAMEBUFFER, impl->framebuffer);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, impl->texture, 0);
  const GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &draw_buffer);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);

  gl.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(old_texture));
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(old_draw));
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(old_read));
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(old_unpack));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return Error{"atmosphere headless: the offscreen framebuffer is incomplete (status 0x" +
                 [status] {
                   char text[16];
                   std::snprintf(text, sizeof text, "%04X", status);
                   return std::string(text);
                 }() +
                 ")"};
  }
  if (Status s = gl::check_gl_errors(gl, "creating the offscreen target"); !s) {
    return Error{s.message()};
  }
  return OffscreenTarget(std::move(impl));
}

unsigned OffscreenTarget::framebuffer() const { return impl_->framebuffer; }
unsigned OffscreenTarget::colour_texture() const { return impl_->texture; }
int OffscreenTarget::width() const { return impl_->width; }
int OffscreenTarget::height() const { return impl_->height; }
OffscreenTarget::Format OffscreenTarget::format() const { return impl_->format; }
DrawTarget OffscreenTarget::draw_target() const {
  return DrawTarget{impl_->framebuffer, Viewport{0, 0, impl_->width, impl_->height}};
}

void OffscreenTarget::clear(float value) {
  const gl::GlApi& gl = impl_->gl;
  GLint old_draw = 0;
  gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &old_draw);
  std::array<GLfloat, 4> old_clear{};
  gl.GetFloatv(GL_COLOR_CLEAR_VALUE, old_clear.data());
  const GLboolean scissor = gl.IsEnabled(GL_SCISSOR_TEST);
  std::array<GLboolean, 4> mask{};
  gl.GetBooleanv(GL_COLOR_WRITEMASK, mask.data());
  gl.Disable(GL_SCISSOR_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, impl_->framebuffer);
  gl.ClearColor(value, value, value, value);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.ClearColor(old_clear[0], old_clear[1], old_clear[2], old_clear[3]);
  gl.ColorMask(mask[0], mask[1], mask[2], mask[3]);
  if (scissor) gl.Enable(GL_SCISSOR_TEST);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(old_draw));
}

Result<Image> OffscreenTarget::read() const {
  const gl::GlApi& gl = impl_->gl;
  const int w = impl_->width;
  const int h = impl_->height;
  // The caller's pack state (every parameter: GL_PACK_SWAP_BYTES would swap
  // the floats' bytes) is set aside for a tight readback into client memory.
  gl::GlStateDeclaration declared;
  declared.framebuffers = true;
  declared.pack = true;
  std::optional<gl::GlStateScope> scope(std::in_place, gl, declared);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, impl_->framebuffer);
  gl::set_default_pack_state(gl);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  Image image(w, h);
  const size_t count = static_cast<size_t>(w) * static_cast<size_t>(h) * 4;
  std::vector<float> floats;
  if (impl_->format == Format::kRgba32f) {
    floats.resize(count);
    gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, floats.data());
  } else {
    std::vector<unsigned char> bytes(count);
    gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    floats.resize(count);
    for (size_t i = 0; i < count; ++i) floats[i] = static_cast<float>(bytes[i]) / 255.0f;
  }
  scope.reset();
  if (Status s = gl::check_gl_errors(gl, "reading the offscreen target back"); !s) {
    return Error{s.message()};
  }
  // GL rows run bottom to top; Image rows top to bottom.
  for (int y = 0; y < h; ++y) {
    const float* row = floats.data() + static_cast<size_t>(h - 1 - y) * w * 4;
    for (int x = 0; x < w; ++x) {
      image.at(x, y) = glm::vec4(row[4 * x], row[4 * x + 1], row[4 * x + 2], row[4 * x + 3]);
    }
  }
  return image;
}

// --- render_sky_headless ---------------------------------------------------------

Result<Image> render_sky_headless(const AtmosphereParams& params, const SkyView& view,
                                  const DrawOptions& options, const ColourSettings& colour) {
  Result<HeadlessContext> context = HeadlessContext::create();
  if (!context) return Error{context.message()};
  const GlProcLoader loader = context->loader();
  Result<OffscreenTarget> target =
      OffscreenTarget::create(loader, view.camera.width, view.camera.height);
  if (!target) return Error{target.message()};
  Result<SkyRenderer> renderer = SkyRenderer::create(loader);
  if (!renderer) return Error{renderer.message()};
  if (Status s = renderer->set_atmosphere(params); !s) return Error{s.message()};
  if (Status s = renderer->set_colour(colour); !s) return Error{s.message()};
  target->clear(0.0f);
  if (Status s = renderer->draw(view, target->draw_target(), options); !s) {
    return Error{s.message()};
  }
  return target->read();
}

}  // namespace atmosphere
