// The full suite (ctest label "stress"): every corner, over a million float rays.
#include "stress/stress_scale.h"

namespace atmosphere::stress {

const StressScale& stress_scale() {
  static const StressScale scale = [] {
    StressScale s;
    s.full = true;
    s.view_grid = 64;
    s.sun_grid = 16;
    s.azimuth_grid = 2;
    s.points_along_ray = 16;
    s.reference_view_grid = 16;
    s.reference_sun_grid = 4;
    s.reference_points_along_ray = 8;
    s.every_gpu_corner = true;
    return s;
  }();
  return scale;
}

}  // namespace atmosphere::stress
