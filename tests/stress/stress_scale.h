// How much of the corner table a stress executable covers: the quick subset
// (tests/run.sh, seconds) or the full suite (ctest label "stress"). Each
// executable links one definition (stress_scale_quick.cpp or
// stress_scale_full.cpp) with the same test sources.
#pragma once

namespace atmosphere::stress {

struct StressScale {
  bool full = false;  // every atmosphere corner (else those marked quick)
  // CPU, float shader functions: uniform cosines over [-1, 1] added to the
  // corner cosines of the view and of the sun, extra sun azimuths, and the
  // points sampled along each ray for the transmittance's monotonicity.
  int view_grid = 8;
  int sun_grid = 2;
  int azimuth_grid = 0;
  int points_along_ray = 8;
  // CPU, double reference: the same for its (slower) rays.
  int reference_view_grid = 4;
  int reference_sun_grid = 1;
  int reference_points_along_ray = 4;
  // GPU: the equirect frames' size: an odd height puts the middle row's
  // pixel centres on the horizon (elevation pi/2 - pi (j + 0.5) / h = 0 within
  // float rounding), the top and bottom rows next to the zenith and the nadir.
  int frame_width = 32;
  int frame_height = 17;
  bool every_gpu_corner = false;  // every altitude and sun (else a subset)
};

const StressScale& stress_scale();

}  // namespace atmosphere::stress
