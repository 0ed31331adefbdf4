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
  // intervals per texel, [1, 1024].
  int sky_view_width = 192;
  int sky_view_height = 128;
  int sky_view_samples = 32;
  // The transmittance table: texels along the view zenith cosine and the
  // altitude, [2, 4096]; quadrature intervals per part of each texel's ray,
  // [1, 4096].
  int transmittance_width = 512;
  int transmittance_height = 256;
  int transmittance_samples = 250;
  // The aerial perspective: texels of the volume across the image, [2, 512];
  // slices along the view rays, [2, 512]; march intervals per texel of a
  // slice, [1, 1024]; the last slice's distance (m), > 0, or 0 for the
  // longest line of sight in the atmosphere from the camera (scene points
  // beyond the last slice take its values).
  AerialMethod aerial = AerialMethod::kVolume;
  int aerial_volume_width = 32;
  int aerial_volume_height = 32;
  int aerial_volume_depth = 32;
  int aerial_volume_samples = 16;
  double aerial_volume_max_distance_m = 0.0;
};

// Checks every knob; the message names the field, its value and the valid range.
Status validate(const QualitySettings& quality);

}  // namespace atmosphere
