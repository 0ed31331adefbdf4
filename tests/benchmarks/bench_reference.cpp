// Cost of the reference integrator: a 512x256 equirectangular view of the earth
// preset (sun 10 degrees up, camera 1 m above the ground), with the default node
// counts, at 48 and at 3 wavelengths. The counters report the quadrature nodes
// evaluated per second; the 48/3 ratio of the two run times shows what the
// spectrum itself costs (the column densities are shared by every wavelength).
//   build/tests/benchmarks/bench_reference [--benchmark_filter=...]
#include <benchmark/benchmark.h>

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

}  // namespace
}  // namespace atmosphere

BENCHMARK_MAIN();
