// The sky pass at 1280x720 on OSMesa (llvmpipe), as a ratio to an empty
// full-screen pass (a constant colour through the same full-screen triangle into
// the same RGBA32F target) measured in the same run: the march for the spectral
// (24 wavelengths) and RGB modes, the sky-view table (the default) built once and
// rebuilt every frame; and the transmittance table's CPU build time.
//   build/tests/benchmarks/bench_sky_pass
// Measured (llvmpipe, Mesa 22.3.6, LLVM 15, 2 cores shared with other work; the
// ratio is the number to compare, the milliseconds move with the machine's
// load), default DrawOptions (32 view intervals), two interleaved runs each:
//   before: one march per band, view transmittance from two table lookups per
//   node: rgb 2498 / 2426 ms = 1358 / 1543 x, spectral 12393 / 12434 ms =
//   6736 / 7910 x the empty pass (1.8 / 1.6 ms);
//   now: one march for all bands, view transmittance from the column densities
//   accumulated along it, Simpson's rule where the sunlight is smooth: rgb
//   1045 / 817 ms = 600 / 510 x, spectral 3297 / 2727 ms = 1892 / 1703 x the
//   empty pass (1.7 / 1.6 ms);
//   split at the planet's shadow (LP_NUM_THREADS=0, CPU time, against the
//   unsplit march interleaved in the same session, a busier machine): rgb
//   1441 / 1394 ms against 1567 / 1617 ms, spectral 5478 / 5243 ms against
//   5231 / 5660 ms; the instruction counts (callgrind): 0.99x and 1.004x;
//   the sky-view table (the default since, LP_NUM_THREADS=0): spectral built
//   once 20.4 ms = 25x, rebuilt every frame 160 ms = 196x (rgb 60.9 ms = 75x),
//   against the march's rgb 1447 ms = 1773x and spectral 4817 ms = 5900x in the
//   same run (empty pass 0.82 ms);
//   with multiple scattering (its table looked up at every node, the default
//   since): built once 21.8 ms = 18.3x, rebuilt 212 ms = 178x (rgb 71.4 ms =
//   60x), the march rgb 1730 ms = 1450x, spectral 7493 ms = 6279x (empty pass
//   1.19 ms, a busier machine).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include "atmosphere/headless.h"
#include "atmosphere/params.h"
#include "atmosphere/quality.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/gpu_timing.h"
#include "transmittance_table.h"

namespace {

using namespace atmosphere;         // NOLINT
using namespace atmosphere::bench;  // NOLINT

SkyView game_view() {
  SkyView view;
  view.camera.model = CameraModel::kPerspective;
  view.camera.width = kWidth;
  view.camera.height = kHeight;
  view.camera.fov_rad = radians(90.0);
  view.camera.pitch_rad = radians(10.0);
  view.altitude_m = 2.0;
  view.sun_elevation_rad = radians(15.0);
  return view;
}

// The sky pass by `method`; with `rebuild`, the sun's elevation nudged every
// frame so that the sky-view table is rebuilt every frame (a moving sun or a
// climbing camera), else the table is built once, before the timed frames.
void sky_pass(benchmark::State& state, const std::string& name, const ColourSettings& colour,
              SkyMethod method, bool rebuild = false) {
  Gpu& g = gpu();
  Result<SkyRenderer> renderer = SkyRenderer::create(g.context.loader());
  QualitySettings quality;
  quality.sky = method;
  if (!renderer || !renderer.value().set_colour(colour).ok() ||
      !renderer.value().set_quality(quality).ok() || !renderer.value().prepare().ok()) {
    state.SkipWithError("renderer setup failed");
    return;
  }
  SkyView view = game_view();
  const DrawTarget target = g.target.draw_target();
  if (!renderer.value().draw(view, target).ok()) state.SkipWithError("draw failed");
  int frame = 0;
  time_frames(state, name, [&] {
    if (rebuild) view.sun_elevation_rad = radians(15.0 + 0.01 * (++frame % 2));
    if (!renderer.value().draw(view, target).ok()) state.SkipWithError("draw failed");
  });
}

void BM_SkyPassSpectral(benchmark::State& state) {
  sky_pass(state, "sky march spectral (24 wavelengths)", ColourSettings::spectral(),
           SkyMethod::kMarch);
}
void BM_SkyPassRgb(benchmark::State& state) {
  sky_pass(state, "sky march rgb (3 wavelengths)", ColourSettings::rgb(), SkyMethod::kMarch);
}
void BM_SkyViewTableSpectral(benchmark::State& state) {
  sky_pass(state, "sky-view table spectral (24), built once", ColourSettings::spectral(),
           SkyMethod::kSkyViewTable);
}
void BM_SkyViewTableSpectralRebuilt(benchmark::State& state) {
  sky_pass(state, "sky-view table spectral (24), rebuilt every frame", ColourSettings::spectral(),
           SkyMethod::kSkyViewTable, true);
}
void BM_SkyViewTableRgbRebuilt(benchmark::State& state) {
  sky_pass(state, "sky-view table rgb, rebuilt every frame", ColourSettings::rgb(),
           SkyMethod::kSkyViewTable, true);
}

void BM_TransmittanceTableBuild(benchmark::State& state, int wavelengths) {
  const AtmosphereParams params = earth_preset();
  const std::vector<double> nm =
      wavelengths == 3 ? rgb_wavelengths_nm() : uniform_wavelengths(wavelengths);
  double total = 0.0;
  for (auto _ : state) {
    Result<TransmittanceTable> table = build_transmittance_table(params, nm);
    if (!table) state.SkipWithError(table.message().c_str());
    total += table->build_seconds;
    benchmark::DoNotOptimize(table->data.data());
  }
  seconds_per_frame()["table " + std::to_string(wavelengths)] =
      total / static_cast<double>(state.iterations());
}

BENCHMARK(BM_EmptyPass)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_SkyPassSpectral)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_SkyPassRgb)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_SkyViewTableSpectral)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_SkyViewTableSpectralRebuilt)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_SkyViewTableRgbRebuilt)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(BM_TransmittanceTableBuild, rgb, 3)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_TransmittanceTableBuild, spectral24, 24)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  if (!run_benchmarks(argc, argv)) return 1;
  std::printf("\n%s, %dx%d, perspective 90 deg, sun 15 deg\n", gpu().context.description().c_str(),
              kWidth, kHeight);
  print_ratios("sky");
  for (const auto& [name, seconds] : seconds_per_frame()) {
    if (name.rfind("table", 0) == 0) {
      std::printf("transmittance table build, %s wavelengths: %.1f ms (512x256 default size)\n",
                  name.substr(6).c_str(), seconds * 1e3);
    }
  }
  return 0;
}
