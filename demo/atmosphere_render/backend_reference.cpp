// The reference backend: the library's double-precision, full-spectrum
// ReferenceIntegrator (single scattering with shadow marching, sun disk, ground),
// with a scene through its Scene callback: the demo scene ray-cast over the
// triangles the GPU rasterises, or the test scene's one distance and colour.
// With --scattering-orders N > 1 or all, the sky is path traced instead
// (PathTracer: multiple scattering, Monte Carlo; no scene).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>

#include "atmosphere/colour.h"
#include "atmosphere/path_tracer.h"
#include "atmosphere/reference.h"
#include "atmosphere/spectrum.h"
#include "backend.h"
#include "cli_common.h"
#include "demo_scene.h"

namespace atmosphere_render {
namespace {

// The Scene callback of a RenderScene; empty for none. The callback receives
// the camera's planet-centred position, (0, 0, bottom radius + altitude): the
// demo's world has the ground at z = 0 below it.
atmosphere::Scene scene_callback(const RenderScene& scene, double bottom_radius_m) {
  switch (scene.kind) {
    case RenderScene::Kind::kNone:
      return {};
    case RenderScene::Kind::kDistance:
      return [point = atmosphere::ScenePoint{scene.distance_m, scene.colour}](
                 const glm::dvec3&, const glm::dvec3&) { return std::optional(point); };
    case RenderScene::Kind::kDemo:
      return reference_scene(scene.demo, bottom_radius_m);
  }
  return {};
}

class ReferenceBackend final : public Backend {
 public:
  void add_options(CLI::App& render) override {
    const atmosphere::ReferenceOptions defaults;
    view_samples_ = defaults.view_samples;
    shadow_samples_ = defaults.shadow_samples;
    threads_ = defaults.threads;
    const std::string group = "Reference backend";
    render.add_option("--view-samples", view_samples_, "Quadrature nodes along each view ray")
        ->group(group)
        ->capture_default_str();
    render
        .add_option("--shadow-samples", shadow_samples_, "Quadrature nodes along each shadow ray")
        ->group(group)
        ->capture_default_str();
    render.add_option("--threads", threads_, "Worker threads (0: every hardware thread)")
        ->group(group)
        ->capture_default_str();
    samples_option_ =
        render
            .add_option("--samples", samples_,
                        "Path tracer: paths per wavelength per pixel, 2.." +
                            std::to_string(kMaxPathSamples) + " (default " +
                            std::to_string(atmosphere::PathTracerOptions{}.samples) + ")")
            ->group(group);
    seed_option_ = render.add_option("--seed", seed_, "Path tracer: the random seed (default 1)")
                       ->group(group);
  }

  atmosphere::Result<ScatteringChoice> scattering(const RenderOptions& options) const {
    return parse_scattering_choice(
        options.scattering_orders ? &*options.scattering_orders : nullptr,
        samples_option_->count() > 0 ? &samples_ : nullptr,
        seed_option_->count() > 0 ? &seed_ : nullptr);
  }

  atmosphere::Status check_options(const RenderOptions& options) const override {
    if (options.quality) {
      return atmosphere::Error{
          "--quality and --error-budget set the GPU renderer's tables, samples and colour; the "
          "reference backend has none (use --wavelengths, --view-samples, --shadow-samples)"};
    }
    atmosphere::Status s = check_int_range("--view-samples", view_samples_, 1, 1 << 20);
    if (s) s = check_int_range("--shadow-samples", shadow_samples_, 1, 1 << 20);
    if (s) s = check_int_range("--threads", threads_, 0, 4096);
    if (!s) return s;
    const auto choice = scattering(options);
    if (!choice) return choice.status();
    if (choice->path_traced() && options.scene.kind != RenderScene::Kind::kNone) {
      return atmosphere::Error{
          "--scattering-orders " + *options.scattering_orders +
          ": the path tracer renders the sky only; a scene (--scene demo, --scene-distance) "
          "needs --scattering-orders 1"};
    }
    return s;
  }

  atmosphere::Result<RenderOutput> render(const atmosphere::AtmosphereParams& params,
                                          const atmosphere::SkyView& view,
                                          const RenderOptions& options) override {
    const auto choice = scattering(options);
    if (!choice) return atmosphere::Error{choice.message()};
    if (choice->path_traced()) return path_trace(params, view, options, *choice);
    atmosphere::ReferenceOptions reference;
    if (options.wavelengths) {
      reference.wavelengths_nm = atmosphere::uniform_wavelengths(*options.wavelengths);
    }
    reference.view_samples = view_samples_;
    reference.shadow_samples = shadow_samples_;
    reference.threads = threads_;
    reference.sun_disk = options.sun_disk;
    const atmosphere::ReferenceIntegrator integrator(params, reference);
    atmosphere::ReferenceCost cost;
    RenderOutput out;
    out.image = integrator.render(view, &cost, options.progress,
                                  scene_callback(options.scene, params.bottom_radius_m));
    char summary[128];
    std::snprintf(summary, sizeof summary, "%zu wavelengths, %.3g samples/s",
                  reference.wavelengths_nm.size(), cost.samples_per_second());
    out.summary = summary;
    return out;
  }

 private:
  atmosphere::Result<RenderOutput> path_trace(const atmosphere::AtmosphereParams& params,
                                              const atmosphere::SkyView& view,
                                              const RenderOptions& options,
                                              const ScatteringChoice& choice) const {
    atmosphere::PathTracerOptions pt;
    if (options.wavelengths)
      pt.wavelengths_nm = atmosphere::uniform_wavelengths(*options.wavelengths);
    pt.samples = choice.samples;
    pt.seed = choice.seed;
    pt.max_orders = choice.max_orders;
    pt.recorded_orders = 0;
    pt.view_samples = view_samples_;
    pt.shadow_samples = shadow_samples_;
    pt.threads = threads_;
    pt.sun_disk = options.sun_disk;
    auto tracer = atmosphere::make_path_tracer(params, pt);
    if (!tracer) return atmosphere::Error{tracer.message()};
    const auto start = std::chrono::steady_clock::now();
    const atmosphere::PathTracer::Rendered rendered = tracer->render(view, options.progress);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The standard error relative to the pixel's luminance, averaged over the
    // pixels with a view ray.
    double relative = 0.0;
    size_t pixels = 0;
    std::uint64_t rays = 0;
    for (size_t i = 0; i < rendered.image.pixels.size(); ++i) {
      const glm::vec4& c = rendered.image.pixels[i];
      if (c.a == 0.0f) continue;
      ++rays;
      const glm::vec4& e = rendered.standard_error.pixels[i];
      const double y = atmosphere::luminance_of_linear_srgb(glm::dvec3(c));
      if (y > 0.0) {
        relative += atmosphere::luminance_of_linear_srgb(glm::dvec3(e)) / y;
        ++pixels;
      }
    }
    RenderOutput out;
    out.image = rendered.image;
    char summary[192];
    const std::string orders = choice.max_orders == 0 ? "all" : std::to_string(choice.max_orders);
    std::snprintf(summary, sizeof summary,
                  "path traced, orders %s, %d samples, seed %llu, %zu wavelengths, %.3g paths/s, "
                  "mean relative standard error %.2g%%",
                  orders.c_str(), choice.samples, static_cast<unsigned long long>(choice.seed),
                  pt.wavelengths_nm.size(),
                  seconds > 0.0 ? static_cast<double>(rays) * choice.samples *
                                      static_cast<double>(pt.wavelengths_nm.size()) / seconds
                                : 0.0,
                  pixels > 0 ? 100.0 * relative / static_cast<double>(pixels) : 0.0);
    out.summary = summary;
    return out;
  }

  int view_samples_ = 0;
  int shadow_samples_ = 0;
  int threads_ = 0;
  std::string samples_;
  std::string seed_;
  CLI::Option* samples_option_ = nullptr;
  CLI::Option* seed_option_ = nullptr;
};

const BackendRegistration kReference{
    "reference", "double-precision full-spectrum reference integrator (slow, exact)", 0,
    [] { return std::make_unique<ReferenceBackend>(); }};

}  // namespace
}  // namespace atmosphere_render
