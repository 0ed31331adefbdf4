// The transmittance table: build time at the default size (3 and 48 wavelengths),
// and, printed before the timings, its lookup error against the double-precision
// optical depth for a sweep of sizes (the measurement behind the default size in
// atmosphere/transmittance_table.h). Run: build/tests/benchmarks/bench_transmittance_table
// (--no-sweep skips the error table).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/spectrum.h"
#include "shader_uniforms.h"
#include "support/transmittance_error.h"
#include "transmittance_table.h"

namespace {

using namespace atmosphere;

void BM_BuildTransmittanceTable(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const std::vector<double> wavelengths =
      count == 3 ? rgb_wavelengths_nm() : uniform_wavelengths(count);
  const AtmosphereParams params = earth_preset();
  for (auto _ : state) {
    Result<TransmittanceTable> table = build_transmittance_table(params, wavelengths);
    benchmark::DoNotOptimize(table);
  }
  state.counters["texels"] = kDefaultTransmittanceWidth * kDefaultTransmittanceHeight;
  state.counters["layers"] = band_count(count);
}
BENCHMARK(BM_BuildTransmittanceTable)->Arg(3)->Arg(48)->Unit(benchmark::kMillisecond);

void print_error_sweep() {
  const AtmosphereParams params = earth_preset();
  const std::vector<double> wavelengths = uniform_wavelengths(48);
  testing::TableErrorGrid grid;
  grid.altitudes = 40;
  grid.directions = 200;
  grid.reference_samples = 2048;
  std::printf(
      "Transmittance table lookup error, earth preset, 48 wavelengths, where T > 1e-4\n"
      "(relative error of T; 'beyond' subtracts the reference's spread over the\n"
      "neighbouring float inputs, see tests/support/transmittance_error.h)\n\n");
  std::printf("%10s %7s %8s | %10s %10s %10s | %10s %10s %10s\n", "size", "samples", "build s",
              "top max", "top mean", "top beyond", "gnd max", "gnd mean", "gnd beyond");
  const std::vector<std::pair<int, int>> sizes = {{128, 32},  {256, 64},  {256, 128}, {512, 128},
                                                  {256, 256}, {512, 192}, {512, 256}, {1024, 256}};
  for (const auto& [w, h] : sizes) {
    for (int samples : {kDefaultTransmittanceSamples}) {
      TransmittanceTableOptions options;
      options.width = w;
      options.height = h;
      options.samples = samples;
      const Result<TransmittanceTable> table =
          build_transmittance_table(params, wavelengths, options);
      if (!table.ok()) {
        std::printf("%s\n", table.message().c_str());
        return;
      }
      grid.sky_rays = true;
      grid.ground_rays = false;
      const testing::TableErrorStats top = testing::measure_table_error(params, *table, grid);
      grid.sky_rays = false;
      grid.ground_rays = true;
      const testing::TableErrorStats ground = testing::measure_table_error(params, *table, grid);
      std::printf(
          "%4d x %-4d %7d %8.3f | %10.2e %10.2e %10.2e | %10.2e %10.2e %10.2e%s\n", w, h, samples,
          table->build_seconds, top.max_relative, top.mean_relative, top.max_beyond_conditioning,
          ground.max_relative, ground.mean_relative, ground.max_beyond_conditioning,
          (w == kDefaultTransmittanceWidth && h == kDefaultTransmittanceHeight) ? "  (default)"
                                                                                : "");
    }
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool sweep = true;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-sweep") == 0) {
      sweep = false;
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (sweep) print_error_sweep();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
