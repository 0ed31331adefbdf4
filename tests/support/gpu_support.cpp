#include "support/gpu_support.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "atmosphere/units.h"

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

}  // namespace atmosphere::testing
