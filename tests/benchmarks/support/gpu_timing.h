// What the GPU benchmarks share: one OSMesa context with a 1280x720 RGBA32F
// target, the empty full-screen pass every cost is a ratio to (the library's
// EmptyPass, atmosphere/frame_timing.h, as `atmosphere-render bench` times it,
// into the same target), and the table of measured seconds per frame that
// main() prints as ratios. The ratio is the number to compare: the
// milliseconds move with the machine's load.
#pragma once

#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <string>

#include "atmosphere/headless.h"
#include "gl/core/gl_api.h"

namespace atmosphere::bench {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

struct Gpu {
  HeadlessContext context;
  gl::GlApi gl;
  OffscreenTarget target;
};
Gpu& gpu();

// Seconds per frame by name, filled by time_frames().
std::map<std::string, double>& seconds_per_frame();

// Times `frame` (which draws one frame) over the benchmark's iterations, each
// followed by glFinish, after one untimed frame (llvmpipe compiles a shader's
// variant on its first use); records it under `name`.
void time_frames(benchmark::State& state, const std::string& name,
                 const std::function<void()>& frame);

// The empty full-screen pass, recorded as "empty".
void BM_EmptyPass(benchmark::State& state);

// Google Benchmark's main: parses the flags and runs the benchmarks; false on
// an unrecognised flag.
bool run_benchmarks(int argc, char** argv);

// Prints every recorded frame whose name starts with `prefix` as ms and as a
// ratio to the empty pass.
void print_ratios(const std::string& prefix);

}  // namespace atmosphere::bench
