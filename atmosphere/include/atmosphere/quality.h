// The renderer's quality knobs: how the sky and the aerial perspective are
// computed, and the size and sample count of every table it builds. Each knob
// trades run time against error; tests/benchmarks and `atmosphere-render bench`
// measure both, and the defaults come from those measurements.
#pragma once

#include <string>

#include "atmosphere/result.h"

namespace atmosphere {

enum class SkyMethod {
  // A lookup per pixel in the sky-view table (the sky seen from the camera's
  // altitude for the sun's elevation), rebuilt only when either changes; the
  // fast path. The sky pass marches instead where the table misses the error
  // targets: with the sun below the camera's horizon (the planet's shadow) and
  // with the camera in the top third of the atmosphere or above it (the limb).
  kSkyViewTable,
  // A march per pixel (the path the table is built with; for comparison).
  kMarch,
};

enum class AerialMethod {
  // Trilinear lookups in the aerial-perspective volume (the atmosphere and fog
  // medium between the camera and a set of distances along a coarse grid of
  // view rays), rebuilt when the view or the sun changes; the fast path. With a
  // fog medium the composite marches instead (the volume cannot resolve a thin
  // fog layer along grazing rays).
  kVolume,
  // A march per scene pixel (the path the volume is built with).
  kMarch,
};

struct QualitySettings {
  SkyMethod sky = SkyMethod::kSkyViewTable;
  // The sky-view table: texels of azimuth from the sun, [2, 4096]; texels of
  // zenith angle, even, [2, 4096] (half above the horizon, half below); march
  // intervals per texel, [1, 1024]. The defaults are the cheapest measured
  // that keep the horizon at sunset within 3 % of the march
  // (tests/test_gpu_continuity.cpp; 128 x 96 errs by over 6 % there, though
  // atmosphere-render bench's coarser suite sees no difference).
  int sky_view_width = 192;
  int sky_view_height = 128;
  int sky_view_samples = 32;
  // The transmittance table: texels along the view zenith cosine and the
  // altitude, [2, 4096]; quadrature intervals per part of each texel's ray,
  // [1, 4096]. Built on the GPU when the atmosphere changes. The defaults are
  // the cheapest measured that keep the sky where 512 x 256 x 250 (the CPU
  // build's default, max 5.7e-4 relative error of T) puts it: over the view
  // suite of tests/test_gpu_vs_reference.cpp (atmosphere-compare --size 48
  // --equirect-size 64x32 --sky march --transmittance ...), each view's mean
  // and p99 luminance error and p99 CIEDE2000 move from 512 x 256 x 250's by
  // at most (mean / p99 / dE00; the GPU build's time, 24 wavelengths,
  // llvmpipe on one thread, min of 10, bench_gpu_tables --sweep; max / mean
  // relative error of T, 48 wavelengths, T > 1e-4, bench_transmittance_table):
  //   512 x 256 x 250: 0 (the worst view: 0.213% / 1.336% / 0.629)   201 ms, 5.7e-4 / 4.2e-5
  //   256 x 128 x 128: 0.005% / 0.007% / 0.003    28 ms
  //   256 x 128 x  64: 0.018% / 0.050% / 0.004    16 ms, 3.4e-3 / 3.0e-4
  //   192 x  96 x  96: 0.011% / 0.014% / 0.006    14 ms, 2.7e-3 / 1.7e-4
  //   256 x  64 x  64: 0.023% / 0.055% / 0.008   9.3 ms, 8.5e-3 / 4.0e-4
  //   128 x  64 x  64: 0.021% / 0.056% / 0.016   3.8 ms, 8.5e-3 / 5.0e-4 (default)
  //   128 x  32 x  32: 0.059% / 0.185% / 0.028   1.1 ms
  //    64 x  32 x  32: 0.050% / 0.128% / 0.049   0.5 ms, 2.2e-2 / 2.2e-3
  // The worst view's errors stay 0.21% / 1.28% / 0.63 at the default: the sky
  // sees the table only in the sunlight, whose error its own (view march,
  // wavelengths) dominates; the table's rows matter more than its width. A
  // scene's aerial perspective sees more of it: the demo's hazy sunset
  // (atmosphere-render --scene demo --size 96x64 --preset earth-hazy
  // --sun-elevation 2 --sun-azimuth 20) has a p99 luminance error of 0.42%
  // against the reference here, 0.24% at 512 x 256 x 250 (mean 0.034% and
  // 0.037%).
  int transmittance_width = 128;
  int transmittance_height = 64;
  int transmittance_samples = 64;
  // The aerial perspective: texels of the volume across the image, [2, 512];
  // slices along the view rays, [2, 512]; march intervals per texel of a
  // slice, [1, 1024]; the last slice's distance (m), > 0, or 0 for the
  // longest line of sight in the atmosphere from the camera (scene points
  // beyond the last slice take its values). The defaults keep
  // tests/test_gpu_aerial_perspective.cpp's 72 views within the targets (p99
  // 1.83 %; 8 intervals: 4.1 %).
  AerialMethod aerial = AerialMethod::kVolume;
  int aerial_volume_width = 32;
  int aerial_volume_height = 32;
  int aerial_volume_depth = 32;
  int aerial_volume_samples = 16;
  double aerial_volume_max_distance_m = 0.0;
  // The multiple-scattering table (Hillaire 2020; DrawOptions and
  // CompositeOptions::multiple_scattering turn it on): texels of the sun's
  // zenith cosine and of altitude, [2, 256]; directions per texel, zenith
  // cosines [1, 64] times azimuths over half the circle [1, 64] (the mirror
  // half comes free); march nodes along each direction, [2, 256]. Built on
  // the GPU when the atmosphere changes. The defaults from atmosphere-compare
  // --scattering-orders all --ms-table (earth, fisheye from 0 m and 10 km,
  // sun 2 and 30 deg, mean luminance error against the path tracer): 8
  // zenith directions err by up to 1.4 % more than 16, 32 gain up to 0.3 %;
  // 32 rows of altitude, 20 nodes or 2 azimuth directions change < 0.1 %,
  // 16 texels of the sun's cosine 0.3 % at sun 2 deg.
  int multiple_scattering_width = 32;
  int multiple_scattering_height = 16;
  int multiple_scattering_zenith_directions = 16;
  int multiple_scattering_azimuth_directions = 4;
  int multiple_scattering_samples = 12;
  // Passes of the fixed-point iteration after Hillaire's table, [0, 8] (0:
  // Hillaire 2020 alone; each pass costs as much as the first, and multiplies
  // the error of the orders it carries by about 0.1-0.4: multiple_scattering.glsl).
  int multiple_scattering_iterations = 1;
};

// Checks every knob; the message names the field, its value and the valid range.
Status validate(const QualitySettings& quality);

}  // namespace atmosphere
