// `atmosphere-render bench`: the sweep over the quality knobs and what it
// measures for each configuration, on the GL backend (OSMesa):
//  - cost: the demo scene as an engine draws a frame (demo_frame.h: geometry,
//    the sky, then the aerial perspective under OpenGL exp2 fog) at 1280x720, with
//    the camera's yaw and the sun's elevation nudged every frame so that the
//    renderer's own change detection rebuilds every per-frame table (the
//    sky-view table, the aerial-perspective volume); the median frame time,
//    each frame ended with glFinish, as a ratio to an empty full-screen pass
//    (frame_timing.h) timed just before it into the same target. The per-frame
//    table builds are the median of those frames minus the median of frames
//    that repeat the view (and so rebuild nothing), interleaved with them.
//  - error: against the double-precision reference (48 wavelengths), over a
//    fixed suite of small views, computed once per run: the sky (fisheye and
//    equirect, the earth preset, sun -4 to 90 degrees, camera from the ground
//    to 100 km) and the demo scene (perspective, earth with the same exp2
//    fog). Each statistic is the worst over the suite's views.
// The configurations are a table built from RenderQuality values (the library's
// knobs, quality_presets.h): the default, the presets, and one knob at a time
// around the default and around the fast paths (sky-view table and volume on),
// plus a few cheap combinations. A new knob is a new axis in bench.cpp.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"
#include "atmosphere/image_compare.h"
#include "atmosphere/params.h"
#include "atmosphere/quality_presets.h"
#include "atmosphere/result.h"

namespace atmosphere_render {

struct BenchConfig {
  atmosphere::RenderQuality quality;
  std::string name;                   // to_string(quality)
  std::optional<std::string> preset;  // the preset it is
  bool is_default = false;            // RenderQuality{}
};

// The sweep: `quick` is the presets and the default only. Distinct
// configurations, the default first.
std::vector<BenchConfig> bench_configs(bool quick);

enum class SuiteSize {
  kFull,   // 60 sky views (fisheye 48x48, equirect 64x32) + 18 scene views (64x36)
  kQuick,  // 16 sky views (fisheye 32x32, equirect 48x24) + 6 scene views (48x27)
  kTiny,   // 1 + 1 views at 16x9 (for the tool's own tests)
};

struct SuiteView {
  std::string name;    // e.g. "sky-fisheye-alt1000-sun2"
  bool scene = false;  // the demo scene (perspective) in the foggy atmosphere
  atmosphere::SkyView view;
};
std::vector<SuiteView> bench_suite(SuiteSize size);

// The atmospheres: the sky views' (the earth preset) and the timed frame's and
// the scene views' (earth with OpenGL exp2 fog: presets/fog/exp2.json).
atmosphere::AtmosphereParams bench_sky_atmosphere();
atmosphere::AtmosphereParams bench_scene_atmosphere();

struct BenchOptions {
  std::vector<BenchConfig> configs;
  std::vector<SuiteView> suite;
  int frame_width = 1280;
  int frame_height = 720;
  // Frames timed per configuration, after one untimed frame (which compiles
  // what it needs): with per-frame tables, at least min_pairs (rebuilt,
  // repeated) pairs and at most max_pairs; without, at least min_frames and at
  // most 2 max_pairs; either stops once time_budget_s has passed.
  int min_pairs = 3;
  int max_pairs = 8;
  int min_frames = 3;
  double time_budget_s = 3.0;
  // A directory for the reference images, keyed by their inputs (empty: none).
  std::string reference_cache;
  // Progress lines (one per reference view and per configuration).
  std::function<void(const std::string&)> log;
};

struct ViewError {
  std::string view;
  bool scene = false;
  atmosphere::ImageDifference difference;
};

struct BenchRow {
  BenchConfig config;
  atmosphere::QualityMeasurement measured;
  std::vector<ViewError> views;  // per suite view
  int frames = 0;                // timed frames (both kinds)
};

struct BenchResult {
  std::vector<BenchRow> rows;
  std::string gl_description;
  double reference_seconds = 0.0;  // computing (or reading) the reference images
  double total_seconds = 0.0;
};

// Runs the sweep in a fresh OSMesa context; an error is a failure at run time.
atmosphere::Result<BenchResult> run_bench(const BenchOptions& options);

}  // namespace atmosphere_render
