// The reference backend: the library's double-precision, full-spectrum
// ReferenceIntegrator (single scattering with shadow marching, sun disk, ground),
// with a scene through its Scene callback: the demo scene ray-cast over the
// triangles the GPU rasterises, or the test scene's one distance and colour.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>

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
    return s;
  }

  atmosphere::Result<RenderOutput> render(const atmosphere::AtmosphereParams& params,
                                          const atmosphere::SkyView& view,
                                          const RenderOptions& options) override {
    atmosphere::ReferenceOptions reference;
    if (options.wavelengths) {
      reference.wavelengths_nm = atmosphere::uniform_wavelengths(*options.wavelengths);
    }
    reference.view_samples = view_samples_;
    reference.shadow_samples = shadow_samples_;
    reference.threads = threads_;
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
  int view_samples_ = 0;
  int shadow_samples_ = 0;
  int threads_ = 0;
};

const BackendRegistration kReference{
    "reference", "double-precision full-spectrum reference integrator (slow, exact)", 0,
    [] { return std::make_unique<ReferenceBackend>(); }};

}  // namespace
}  // namespace atmosphere_render
