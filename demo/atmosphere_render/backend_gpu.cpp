// The GPU backend (the default): the library's SkyRenderer (GLSL 3.30 sky shader
// with the transmittance table) on an OSMesa context, read back as floats. The
// PNG is encoded from those floats by colour.h (as for every backend), so a PNG
// and a PFM of the same view always agree; the shader's own tone-mapped output
// matches it to +-1 of 255 (tests/test_gpu_context.cpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "atmosphere/headless.h"
#include "atmosphere/renderer.h"
#include "atmosphere/spectrum.h"
#include "backend.h"
#include "cli_common.h"

namespace atmosphere_render {
namespace {

class GpuBackend final : public Backend {
 public:
  void add_options(CLI::App& render) override {
    const std::string group = "GPU backend";
    render
        .add_option("--gpu-view-samples", view_samples_,
                    "Trapezoid intervals along each view ray (GPU)")
        ->group(group)
        ->capture_default_str();
    render.add_option("--colour", colour_, "GPU colour mode: spectral or rgb")
        ->check(CLI::IsMember({"spectral", "rgb"}))
        ->group(group)
        ->capture_default_str();
    render
        .add_flag("--shadow-march", shadow_march_,
                  "March a shadow ray at every sample instead of the table (GPU)")
        ->group(group);
  }

  atmosphere::Status check_options(const RenderOptions& options) const override {
    atmosphere::Status s = check_int_range("--gpu-view-samples", view_samples_, 1, 1024);
    if (s && options.wavelengths) {
      s = check_int_range("--wavelengths", *options.wavelengths, 1,
                          atmosphere::ColourSettings::kMaxWavelengths);
    }
    return s;
  }

  atmosphere::Result<RenderOutput> render(const atmosphere::AtmosphereParams& params,
                                          const atmosphere::SkyView& view,
                                          const RenderOptions& options) override {
    using namespace atmosphere;  // NOLINT
    Result<HeadlessContext> context = HeadlessContext::create();
    if (!context) return Error{context.message()};
    const GlProcLoader loader = context->loader();
    Result<SkyRenderer> renderer = SkyRenderer::create(loader);
    if (!renderer) return Error{renderer.message()};
    if (Status s = renderer.value().set_atmosphere(params); !s) return Error{s.message()};
    const ColourSettings colour = colour_ == "rgb"
                                      ? ColourSettings::rgb()
                                      : ColourSettings::spectral(options.wavelengths.value_or(
                                            ColourSettings::kDefaultSpectralWavelengths));
    if (Status s = renderer.value().set_colour(colour); !s) return Error{s.message()};
    DrawOptions draw;
    draw.exposure = options.exposure;
    draw.view_samples = view_samples_;
    draw.shadow = shadow_march_ ? ShadowMode::kShadowMarch : ShadowMode::kTransmittanceTable;
    if (options.progress) options.progress(0.0);

    RenderOutput out;
    {
      Result<OffscreenTarget> target =
          OffscreenTarget::create(loader, view.camera.width, view.camera.height);
      if (!target) return Error{target.message()};
      target->clear(0.0f);
      if (Status s = renderer.value().draw(view, target->draw_target(), draw); !s) {
        return Error{s.message()};
      }
      Result<Image> image = target->read();
      if (!image) return Error{image.message()};
      out.image = std::move(image).value();
    }
    const RenderReport report = renderer->last_report();
    if (options.progress) options.progress(1.0);
    char summary[160];
    std::snprintf(summary, sizeof summary, "%s, %d wavelengths, table %dx%dx%d built in %.0f ms",
                  colour_ == "rgb" ? "rgb" : "spectral", report.wavelengths, report.table_mu_size,
                  report.table_r_size, report.bands, report.table_build_ms);
    out.summary = summary;
    return out;
  }

 private:
  int view_samples_ = atmosphere::DrawOptions{}.view_samples;
  std::string colour_ = "spectral";
  bool shadow_march_ = false;
};

const BackendRegistration kGpu{"gpu", "OpenGL 3.3 sky shader on OSMesa (llvmpipe), the default",
                               100, [] { return std::make_unique<GpuBackend>(); }};

}  // namespace
}  // namespace atmosphere_render
