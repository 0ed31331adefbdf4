// The sky pass at 1280x720 on OSMesa (llvmpipe), as a ratio to an empty
// full-screen pass (a constant colour through the same full-screen triangle into
// the same RGBA32F target) measured in the same run, for the spectral (24
// wavelengths) and RGB modes; and the transmittance table's CPU build time.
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
//   empty pass (1.7 / 1.6 ms).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include "atmosphere/headless.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_program.h"
#include "transmittance_table.h"

namespace {

using namespace atmosphere;  // NOLINT

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

std::map<std::string, double>& seconds_per_frame() {
  static std::map<std::string, double> m;
  return m;
}

struct Gpu {
  HeadlessContext context;
  gl::GlApi gl;
  OffscreenTarget target;
};

Gpu& gpu() {
  static Gpu* g = [] {
    Result<HeadlessContext> context = HeadlessContext::create();
    if (!context) {
      std::fprintf(stderr, "%s\n", context.message().c_str());
      std::exit(1);
    }
    Result<gl::GlApi> api = gl::GlApi::load(context->loader());
    Result<OffscreenTarget> target = OffscreenTarget::create(context->loader(), kWidth, kHeight);
    if (!api || !target) std::exit(1);
    return new Gpu{std::move(context).value(), *api, std::move(target).value()};
  }();
  return *g;
}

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

void record(benchmark::State& state, const std::string& name, double total_seconds) {
  const double per_frame = total_seconds / static_cast<double>(state.iterations());
  seconds_per_frame()[name] = per_frame;
  state.counters["ms_per_frame"] = per_frame * 1e3;
}

void BM_EmptyPass(benchmark::State& state) {
  Gpu& g = gpu();
  const gl::ShaderSource vertex{"empty.vert.glsl",
                                "#version 330 core\nvoid main() { vec2 p = vec2(float((gl_VertexID "
                                "<< 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - "
                                "1.0, 0.0, 1.0); }\n",
                                {},
                                {}};
  const gl::ShaderSource fragment{
      "empty.frag.glsl",
      "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(0.25, 0.5, 1.0, 1.0); }\n",
      {},
      {}};
  Result<GLuint> program = gl::build_program(g.gl, "empty", vertex, fragment);
  if (!program) {
    state.SkipWithError(program.message().c_str());
    return;
  }
  GLuint vao = 0;
  g.gl.GenVertexArrays(1, &vao);
  g.gl.BindVertexArray(vao);
  g.gl.UseProgram(*program);
  g.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, g.target.framebuffer());
  g.gl.Viewport(0, 0, kWidth, kHeight);
  g.gl.Finish();
  double total = 0.0;
  for (auto _ : state) {
    const auto begin = std::chrono::steady_clock::now();
    g.gl.DrawArrays(GL_TRIANGLES, 0, 3);
    g.gl.Finish();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  record(state, "empty", total);
  g.gl.UseProgram(0);
  g.gl.BindVertexArray(0);
  g.gl.DeleteVertexArrays(1, &vao);
  g.gl.DeleteProgram(*program);
}

void sky_pass(benchmark::State& state, const std::string& name, const ColourSettings& colour) {
  Gpu& g = gpu();
  Result<SkyRenderer> renderer = SkyRenderer::create(g.context.loader());
  if (!renderer || !renderer.value().set_colour(colour).ok() || !renderer.value().prepare().ok()) {
    state.SkipWithError("renderer setup failed");
    return;
  }
  const SkyView view = game_view();
  const DrawTarget target = g.target.draw_target();
  // One untimed frame: the shader's first use compiles its llvmpipe variant.
  (void)renderer.value().draw(view, target);
  g.gl.Finish();
  double total = 0.0;
  for (auto _ : state) {
    const auto begin = std::chrono::steady_clock::now();
    if (!renderer.value().draw(view, target).ok()) state.SkipWithError("draw failed");
    g.gl.Finish();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  record(state, name, total);
}

void BM_SkyPassSpectral(benchmark::State& state) {
  sky_pass(state, "sky spectral (24 wavelengths)", ColourSettings::spectral());
}
void BM_SkyPassRgb(benchmark::State& state) {
  sky_pass(state, "sky rgb (3 wavelengths)", ColourSettings::rgb());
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
  record(state, "table " + std::to_string(wavelengths), total);
}

BENCHMARK(BM_EmptyPass)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_SkyPassSpectral)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_SkyPassRgb)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(BM_TransmittanceTableBuild, rgb, 3)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_TransmittanceTableBuild, spectral24, 24)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const auto& m = seconds_per_frame();
  std::printf("\n%s, %dx%d, perspective 90 deg, sun 15 deg\n", gpu().context.description().c_str(),
              kWidth, kHeight);
  const auto empty = m.find("empty");
  for (const auto& [name, seconds] : m) {
    if (name.rfind("sky", 0) == 0 && empty != m.end() && empty->second > 0.0) {
      std::printf("%-32s %9.1f ms/frame = %7.1f x the empty full-screen pass (%.3f ms)\n",
                  name.c_str(), seconds * 1e3, seconds / empty->second, empty->second * 1e3);
    } else if (name.rfind("table", 0) == 0) {
      std::printf("transmittance table build, %s wavelengths: %.1f ms (512x256 default size)\n",
                  name.substr(6).c_str(), seconds * 1e3);
    }
  }
  return 0;
}
