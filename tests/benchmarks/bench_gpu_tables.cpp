// What an atmosphere change costs now that its tables are built on the GPU
// (OSMesa, llvmpipe), in one run:
//  - a full change: set_atmosphere() with a new value of a field every table
//    depends on (the aerosols' extinction, alternately 1.00 and 1.01 times the
//    earth preset's) and prepare(), which does what the next draw would
//    rebuild (the transmittance table, the RGB mode's colour fit, the
//    uniforms), to glFinish; RGB and spectral (24 wavelengths), default
//    QualitySettings;
//  - a fog-only change (the GL fog's colour), which rebuilds nothing;
//  - the GPU table build alone (both paths, 3 and 24 wavelengths);
//  - the RGB colour fit alone, on the GPU (the renderer's) and on the CPU
//    (its twin, marched_spectra.h);
//  - the CPU table build (the reference build, no longer on the render path)
//    at the old default (512 x 256, 250 intervals) and at the new quality;
//  - the empty full-screen pass at 1280x720 (support/gpu_timing.h), the unit
//    the frame costs are stated in;
// each as the minimum, median and mean over its iterations (the machine's
// other load moves the median; the minimum is the cost), with the ratios
// printed at the end: to the old CPU build (minima) and to the empty pass
// (means, as the empty pass is timed). No timed assertions. LP_NUM_THREADS=0
// (llvmpipe on the calling thread) steadies the numbers.
//   build/tests/benchmarks/bench_gpu_tables
//   build/tests/benchmarks/bench_gpu_tables --sweep   (also: GPU build time per table size)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/rgb_weights.h"
#include "atmosphere/spectrum.h"
#include "gl/passes/colour_fit_pass.h"
#include "gl/passes/transmittance_table_pass.h"
#include "shader_uniforms.h"
#include "support/gpu_timing.h"
#include "transmittance_table.h"

namespace {

using namespace atmosphere;         // NOLINT
using namespace atmosphere::bench;  // NOLINT

// Each measurement's iteration times, seconds.
std::map<std::string, std::vector<double>>& times() {
  static std::map<std::string, std::vector<double>> m;
  return m;
}

double minimum(const std::vector<double>& t) { return *std::min_element(t.begin(), t.end()); }
double median(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
double mean(const std::vector<double>& t) {
  double sum = 0.0;
  for (double s : t) sum += s;
  return sum / static_cast<double>(t.size());
}

// Times `work` (then glFinish) per iteration, after one untimed run.
void record(benchmark::State& state, const std::string& name, const std::function<void()>& work) {
  Gpu& g = gpu();
  work();
  g.gl.Finish();
  std::vector<double>& t = times()[name];
  t.clear();
  for (auto _ : state) {
    const auto begin = std::chrono::steady_clock::now();
    work();
    g.gl.Finish();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  }
  state.counters["min_ms"] = 1e3 * minimum(t);
  state.counters["median_ms"] = 1e3 * median(t);
}

// The earth preset with its aerosols' extinction scaled by 1 or 1.01: a change
// of a field that the table and the colour fit both depend on.
AtmosphereParams changed_atmosphere(int i) {
  AtmosphereParams p = earth_preset();
  if (i % 2 != 0) p.mie->extinction_per_m = p.mie->extinction_per_m.scaled(1.01);
  return p;
}

TransmittanceTableOptions quality_table() {
  const QualitySettings q;
  TransmittanceTableOptions o;
  o.width = q.transmittance_width;
  o.height = q.transmittance_height;
  o.samples = q.transmittance_samples;
  return o;
}

void BM_AtmosphereChange(benchmark::State& state, const std::string& name,
                         const ColourSettings& colour) {
  Result<SkyRenderer> created = SkyRenderer::create(gpu().context.loader());
  if (!created || !created->set_colour(colour).ok() || !created->prepare().ok()) {
    state.SkipWithError("renderer setup failed");
    return;
  }
  SkyRenderer& renderer = created.value();
  int i = 0;
  record(state, "change " + name, [&] {
    ++i;
    const bool ok = renderer.set_atmosphere(changed_atmosphere(i)).ok() && renderer.prepare().ok();
    const RenderReport& r = renderer.last_report();
    if (!ok || !r.table_built || (colour.mode == ColourMode::kRgb && !r.colour_fit_built)) {
      state.SkipWithError(("not a full rebuild: " + r.summary()).c_str());
    }
  });
}
BENCHMARK_CAPTURE(BM_AtmosphereChange, rgb, "rgb", ColourSettings::rgb())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
BENCHMARK_CAPTURE(BM_AtmosphereChange, spectral24, "spectral (24)", ColourSettings::spectral())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);

void BM_FogOnlyChange(benchmark::State& state, const std::string& name,
                      const ColourSettings& colour) {
  Result<SkyRenderer> created = SkyRenderer::create(gpu().context.loader());
  if (!created || !created->set_colour(colour).ok() || !created->prepare().ok()) {
    state.SkipWithError("renderer setup failed");
    return;
  }
  SkyRenderer& renderer = created.value();
  AtmosphereParams foggy = earth_preset();
  foggy.fog = FogParams{};
  foggy.fog->mode = FogMode::kExp;
  foggy.fog->density_per_m = 1e-4;
  int i = 0;
  record(state, "fog colour " + name, [&] {
    ++i;
    foggy.fog->colour = glm::dvec3(i % 2 != 0 ? 0.5 : 0.6, 0.6, 0.7);
    const bool ok = renderer.set_atmosphere(foggy).ok() && renderer.prepare().ok();
    const RenderReport& r = renderer.last_report();
    if (!ok || r.table_built || r.colour_fit_built) {
      state.SkipWithError(("a fog-only change rebuilt: " + r.summary()).c_str());
    }
  });
}
BENCHMARK_CAPTURE(BM_FogOnlyChange, rgb, "rgb", ColourSettings::rgb())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);

// The table build alone, from an uploaded atmosphere block.
void gpu_table(benchmark::State& state, const std::string& name, gl::TablePath path,
               const std::vector<double>& wavelengths, const TransmittanceTableOptions& o) {
  Gpu& g = gpu();
  if (path == gl::TablePath::kCompute && !g.gl.compute_shaders) {
    state.SkipWithError("no compute shaders");
    return;
  }
  const shader::AtmosphereUniforms u = make_atmosphere_uniforms(
      earth_preset(), wavelengths, spectrum_to_xyz_weights(wavelengths), o.width, o.height);
  GLuint buffer = 0;
  g.gl.GenBuffers(1, &buffer);
  g.gl.BindBuffer(GL_UNIFORM_BUFFER, buffer);
  g.gl.BufferData(GL_UNIFORM_BUFFER, sizeof u, &u, GL_STATIC_DRAW);
  g.gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  {
    Result<gl::TransmittanceTablePass> pass = gl::TransmittanceTablePass::create(
        g.gl, {}, path,
        {band_count(static_cast<int>(wavelengths.size())), o.width, o.height, o.samples});
    if (!pass) {
      state.SkipWithError(pass.message().c_str());
    } else {
      record(state, name, [&] { pass->build(buffer); });
    }
  }
  g.gl.DeleteBuffers(1, &buffer);
}

void BM_GpuTableBuild(benchmark::State& state, gl::TablePath path, int count) {
  const std::vector<double> wavelengths =
      count == 3 ? rgb_wavelengths_nm() : uniform_wavelengths(count);
  gpu_table(state,
            std::string("gpu table, ") +
                (path == gl::TablePath::kCompute ? "compute" : "fragment") + ", " +
                std::to_string(count) + " wavelengths",
            path, wavelengths, quality_table());
}
BENCHMARK_CAPTURE(BM_GpuTableBuild, compute3, gl::TablePath::kCompute, 3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
BENCHMARK_CAPTURE(BM_GpuTableBuild, compute24, gl::TablePath::kCompute, 24)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
BENCHMARK_CAPTURE(BM_GpuTableBuild, fragment3, gl::TablePath::kFragment, 3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
BENCHMARK_CAPTURE(BM_GpuTableBuild, fragment24, gl::TablePath::kFragment, 24)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);

void BM_ColourFitGpu(benchmark::State& state) {
  Gpu& g = gpu();
  Result<gl::TablePath> path = gl::choose_table_path(g.gl, TableBuild::kAuto);
  Result<gl::ColourFitPass> pass = gl::ColourFitPass::create(g.gl, {}, *path);
  if (!pass) {
    state.SkipWithError(pass.message().c_str());
    return;
  }
  int i = 0;
  record(state, "rgb fit, gpu", [&] {
    bool built = false;
    if (!pass->fit(changed_atmosphere(++i), rgb_wavelengths_nm(), built)) {
      state.SkipWithError("fit failed");
    }
  });
}
BENCHMARK(BM_ColourFitGpu)->Unit(benchmark::kMillisecond)->Iterations(30);

void BM_ColourFitCpu(benchmark::State& state) {
  int i = 0;
  record(state, "rgb fit, cpu", [&] {
    benchmark::DoNotOptimize(fit_sky_xyz_weights(changed_atmosphere(++i), rgb_wavelengths_nm()));
  });
}
BENCHMARK(BM_ColourFitCpu)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_CpuTableBuild(benchmark::State& state, const std::string& name,
                      const TransmittanceTableOptions& options) {
  const std::vector<double> wavelengths = uniform_wavelengths(24);
  record(state, name, [&] {
    benchmark::DoNotOptimize(build_transmittance_table(earth_preset(), wavelengths, options));
  });
}
BENCHMARK_CAPTURE(BM_CpuTableBuild, old_default, "cpu table, 512x256x250, 24 wavelengths",
                  TransmittanceTableOptions{})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_CpuTableBuild, quality, "cpu table, quality, 24 wavelengths", quality_table())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

BENCHMARK(BM_EmptyPass)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// --sweep: the GPU build (compute path, 24 wavelengths) per table size and
// quadrature, the cost side of the quality defaults (quality.h has the error
// side, from atmosphere-compare).
void print_sweep() {
  const std::vector<double> wavelengths = uniform_wavelengths(24);
  std::printf("\nGPU table build (compute, 24 wavelengths) by size and intervals, min of 10:\n");
  const std::vector<std::tuple<int, int, int>> sizes = {
      {512, 256, 250}, {512, 256, 100}, {256, 128, 128}, {256, 128, 64},
      {192, 96, 96},   {256, 64, 100},  {256, 64, 64},   {128, 64, 100},
      {128, 64, 64},   {128, 32, 32},   {64, 32, 32}};
  for (const auto& [w, h, n] : sizes) {
    TransmittanceTableOptions o;
    o.width = w;
    o.height = h;
    o.samples = n;
    Gpu& g = gpu();
    const shader::AtmosphereUniforms u = make_atmosphere_uniforms(
        earth_preset(), wavelengths, spectrum_to_xyz_weights(wavelengths), w, h);
    GLuint buffer = 0;
    g.gl.GenBuffers(1, &buffer);
    g.gl.BindBuffer(GL_UNIFORM_BUFFER, buffer);
    g.gl.BufferData(GL_UNIFORM_BUFFER, sizeof u, &u, GL_STATIC_DRAW);
    g.gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
    {
      Result<gl::TablePath> path = gl::choose_table_path(g.gl, TableBuild::kAuto);
      Result<gl::TransmittanceTablePass> pass =
          gl::TransmittanceTablePass::create(g.gl, {}, *path, {6, w, h, n});
      if (pass) {
        double best = 1e30;
        for (int k = 0; k < 11; ++k) {
          const auto begin = std::chrono::steady_clock::now();
          pass->build(buffer);
          g.gl.Finish();
          const double s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
          if (k > 0) best = std::min(best, s);
        }
        std::printf("  %4d x %-4d %4d intervals: %8.2f ms\n", w, h, n, 1e3 * best);
      }
    }
    g.gl.DeleteBuffers(1, &buffer);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool sweep = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--sweep") == 0) {
      sweep = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  if (!run_benchmarks(count, args.data())) return 1;
  const QualitySettings q;
  std::printf("\n%s; default quality: transmittance table %dx%d, %d intervals\n",
              gpu().context.description().c_str(), q.transmittance_width, q.transmittance_height,
              q.transmittance_samples);
  const auto empty = seconds_per_frame().find("empty");
  const double empty_s = empty == seconds_per_frame().end() ? 0.0 : empty->second;
  std::printf("%-44s %9s %9s %9s %12s\n", "", "min ms", "median ms", "mean ms", "mean / empty");
  for (const auto& [name, t] : times()) {
    if (t.empty()) continue;
    std::printf("%-44s %9.2f %9.2f %9.2f", name.c_str(), 1e3 * minimum(t), 1e3 * median(t),
                1e3 * mean(t));
    if (empty_s > 0.0) std::printf(" %11.1fx", mean(t) / empty_s);
    std::printf("\n");
  }
  if (empty_s > 0.0) {
    std::printf("empty full-screen pass, %dx%d: %.3f ms (mean)\n", kWidth, kHeight, 1e3 * empty_s);
  }
  const auto& m = times();
  auto min_of = [&](const std::string& name) {
    const auto found = m.find(name);
    return found == m.end() || found->second.empty() ? 0.0 : minimum(found->second);
  };
  const double old_cpu = min_of("cpu table, 512x256x250, 24 wavelengths");
  if (old_cpu > 0.0) {
    std::printf("\nratios (minimum times) to the old CPU table build (%.1f ms):\n", 1e3 * old_cpu);
    for (const char* name :
         {"change rgb", "change spectral (24)", "fog colour rgb",
          "gpu table, compute, 24 wavelengths", "gpu table, fragment, 24 wavelengths",
          "rgb fit, gpu", "rgb fit, cpu", "cpu table, quality, 24 wavelengths"}) {
      const double s = min_of(name);
      if (s > 0.0) {
        std::printf("  %-40s %8.2f ms = 1/%.0f\n", name, 1e3 * s, old_cpu / s);
      }
    }
  }
  const double fit_gpu = min_of("rgb fit, gpu");
  const double fit_cpu = min_of("rgb fit, cpu");
  if (fit_gpu > 0.0 && fit_cpu > 0.0) {
    std::printf("rgb fit: gpu %.2f ms, cpu %.2f ms (%.1fx)\n", 1e3 * fit_gpu, 1e3 * fit_cpu,
                fit_cpu / fit_gpu);
  }
  if (sweep) print_sweep();
  return 0;
}
