#include "support/gpu_timing.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "atmosphere/frame_timing.h"

namespace atmosphere::bench {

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

std::map<std::string, double>& seconds_per_frame() {
  static std::map<std::string, double> m;
  return m;
}

void time_frames(benchmark::State& state, const std::string& name,
                 const std::function<void()>& frame) {
  Gpu& g = gpu();
  frame();
  g.gl.Finish();
  double total = 0.0;
  for (auto _ : state) {
    const auto begin = std::chrono::steady_clock::now();
    frame();
    g.gl.Finish();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  const double per_frame = total / static_cast<double>(state.iterations());
  seconds_per_frame()[name] = per_frame;
  state.counters["ms_per_frame"] = per_frame * 1e3;
}

void BM_EmptyPass(benchmark::State& state) {
  Gpu& g = gpu();
  Result<EmptyPass> pass = EmptyPass::create(g.context.loader());
  if (!pass) {
    state.SkipWithError(pass.message().c_str());
    return;
  }
  time_frames(state, "empty", [&] { pass->draw(g.target.framebuffer(), kWidth, kHeight); });
  g.gl.UseProgram(0);
  g.gl.BindVertexArray(0);
}

bool run_benchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return false;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return true;
}

void print_ratios(const std::string& prefix) {
  const auto& m = seconds_per_frame();
  const auto empty = m.find("empty");
  if (empty == m.end() || !(empty->second > 0.0)) return;
  for (const auto& [name, seconds] : m) {
    if (name.rfind(prefix, 0) != 0) continue;
    std::printf("%-44s %9.1f ms/frame = %7.1f x the empty full-screen pass (%.3f ms)\n",
                name.c_str(), seconds * 1e3, seconds / empty->second, empty->second * 1e3);
  }
}

}  // namespace atmosphere::bench
