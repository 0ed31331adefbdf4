#include "support/gpu_support.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "atmosphere/units.h"
#include "gl/core/gl_api.h"

namespace atmosphere::testing {

HeadlessContext& shared_context() {
  static std::unique_ptr<HeadlessContext> context = [] {
    Result<HeadlessContext> created = HeadlessContext::create();
    if (!created) {
      std::fprintf(stderr, "GPU tests need an OSMesa context: %s\n", created.message().c_str());
      std::abort();
    }
    return std::make_unique<HeadlessContext>(std::move(created).value());
  }();
  (void)context->make_current();
  return *context;
}

Result<Image> render_view(SkyRenderer& renderer, const SkyView& view, const DrawOptions& options,
                          float clear_value) {
  HeadlessContext& context = shared_context();
  const OffscreenTarget::Format format = options.output == OutputMode::kToneMappedSrgb
                                             ? OffscreenTarget::Format::kRgba8
                                             : OffscreenTarget::Format::kRgba32f;
  Result<OffscreenTarget> target =
      OffscreenTarget::create(context.loader(), view.camera.width, view.camera.height, format);
  if (!target) return Error{target.message()};
  target->clear(clear_value);
  if (Status s = renderer.draw(view, target->draw_target(), options); !s) {
    return Error{s.message()};
  }
  return target->read();
}

Result<Image> composite_distance_scene(SkyRenderer& renderer, const SkyView& view,
                                       double distance_m, const glm::dvec3& colour,
                                       const CompositeOptions& options) {
  return composite_distance_scene(shared_context(), renderer, view, distance_m, colour, options);
}

Result<Image> composite_distance_scene(HeadlessContext& context, SkyRenderer& renderer,
                                       const SkyView& view, double distance_m,
                                       const glm::dvec3& colour, const CompositeOptions& options) {
  if (Status s = context.make_current(); !s) return Error{s.message()};
  Result<gl::GlApi> api = gl::GlApi::load(context.loader());
  if (!api) return Error{api.message()};
  const gl::GlApi& gl = *api;
  const int w = view.camera.width;
  const int h = view.camera.height;
  Result<OffscreenTarget> target = OffscreenTarget::create(context.loader(), w, h);
  if (!target) return Error{target.message()};
  GLint previous = 0;
  gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target->framebuffer());
  gl.ClearColor(static_cast<float>(colour.r), static_cast<float>(colour.g),
                static_cast<float>(colour.b), 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previous));
  const std::vector<float> distances(static_cast<size_t>(w) * static_cast<size_t>(h),
                                     static_cast<float>(distance_m));
  GLuint texture = 0;
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, w, h, 0, GL_RED, GL_FLOAT, distances.data());
  gl.BindTexture(GL_TEXTURE_2D, 0);
  CompositeTarget composite{
      target->framebuffer(), {0, 0, w, h}, texture, SceneDepth::kDistanceTexture};
  const Status drawn = renderer.composite(view, composite, options);
  gl.DeleteTextures(1, &texture);
  if (!drawn) return Error{drawn.message()};
  return target->read();
}

QualitySettings small_tables_quality() {
  QualitySettings q;
  q.sky_view_width = 32;
  q.sky_view_height = 16;
  q.sky_view_samples = 8;
  q.transmittance_width = 32;
  q.transmittance_height = 16;
  q.transmittance_samples = 16;
  q.aerial_volume_width = 8;
  q.aerial_volume_height = 8;
  q.aerial_volume_depth = 8;
  q.aerial_volume_samples = 4;
  q.multiple_scattering_width = 8;
  q.multiple_scattering_height = 4;
  q.multiple_scattering_zenith_directions = 4;
  q.multiple_scattering_azimuth_directions = 2;
  q.multiple_scattering_samples = 4;
  q.multiple_scattering_iterations = 1;
  return q;
}

SkyView make_view(CameraModel model, int width, int height, double altitude_m,
                  double sun_elevation_deg, double sun_azimuth_deg) {
  SkyView view;
  view.camera.model = model;
  view.camera.width = width;
  view.camera.height = height;
  view.altitude_m = altitude_m;
  view.sun_elevation_rad = radians(sun_elevation_deg);
  view.sun_azimuth_rad = radians(sun_azimuth_deg);
  return view;
}

std::string test_output_dir(const std::string& fallback) {
  const char* env = std::getenv("ATMOSPHERE_TEST_OUTPUT_DIR");
  std::string dir = env != nullptr && *env != '\0' ? env : fallback;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return dir;
}

DrawOptions single_scattering_draw() {
  DrawOptions options;
  options.multiple_scattering = false;
  return options;
}

CompositeOptions single_scattering_composite() {
  CompositeOptions options;
  options.multiple_scattering = false;
  return options;
}

}  // namespace atmosphere::testing
