// Cost of the reference integrator: a 512x256 equirectangular view of the earth
// preset (sun 10 degrees up, camera 1 m above the ground), with the default node
// counts, at 48 and at 3 wavelengths. The counters report the quadrature nodes
// evaluated per second; the 48/3 ratio of the two run times shows what the
// spectrum itself costs (the column densities are shared by every wavelength).
// BM_ReferenceFog: a smaller view of the same sky without fog, with a height fog
// medium (start distance and opacity cutoff: up to three view-ray pieces and a
// root-find per ray), and with that fog and a scene over the lower half.
//   build/tests/benchmarks/bench_reference [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include "atmosphere/reference.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

void BM_ReferenceEquirect512x256(benchmark::State& state) {
  ReferenceOptions options;
  options.wavelengths_nm = uniform_wavelengths(static_cast<int>(state.range(0)));
  const ReferenceIntegrator reference(earth_preset(), options);
  SkyView view;
  view.camera.model = CameraModel::kEquirect;
  view.camera.width = 512;
  view.camera.height = 256;
  view.sun_elevation_rad = radians(10.0);
  ReferenceCost cost;
  for (auto _ : state) {
    Image image = reference.render(view, &cost);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["nodes_per_s"] = cost.samples_per_second();
  state.counters["wavelengths"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_ReferenceEquirect512x256)
    ->Arg(48)
    ->Arg(3)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// range(0): 0 no fog, 1 height fog, 2 height fog and a scene.
void BM_ReferenceFog(benchmark::State& state) {
  AtmosphereParams params = earth_preset();
  if (state.range(0) >= 1) {
    FogParams fog;
    fog.mode = FogMode::kMedium;
    fog.extinction_per_m = SpectrumSpec::constant(2e-3);  // visibility ~2 km at the ground
    fog.albedo = SpectrumSpec::constant(0.9);
    fog.g = 0.7;
    fog.density = DensityProfile::exponential(200.0);
    fog.ambient_radiance = SpectrumSpec::constant(0.02);
    fog.start_distance_m = 20.0;
    fog.max_opacity = 0.95;
    params.fog = fog;
  }
  // Below the horizon, a ring of hills 3 km away.
  const Scene hills = [](const glm::dvec3&, const glm::dvec3& dir) -> std::optional<ScenePoint> {
    if (dir.z >= 0.0) return std::nullopt;
    return ScenePoint{3000.0 / std::sqrt(1.0 - dir.z * dir.z), glm::dvec3(20.0, 30.0, 10.0)};
  };
  const ReferenceIntegrator reference(params);
  SkyView view;
  view.camera.model = CameraModel::kEquirect;
  view.camera.width = 128;
  view.camera.height = 64;
  view.sun_elevation_rad = radians(10.0);
  ReferenceCost cost;
  for (auto _ : state) {
    Image image = reference.render(view, &cost, {}, state.range(0) == 2 ? hills : Scene{});
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["nodes_per_s"] = cost.samples_per_second();
  state.counters["view_nodes"] = static_cast<double>(cost.view_samples);
  state.counters["shadow_nodes"] = static_cast<double>(cost.shadow_samples);
}
BENCHMARK(BM_ReferenceFog)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace atmosphere

BENCHMARK_MAIN();
