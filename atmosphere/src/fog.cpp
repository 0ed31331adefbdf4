#include "atmosphere/fog.h"

#include <cmath>
#include <limits>

namespace atmosphere {

double fog_max_extinction_per_m(const FogParams& fog) {
  return fog.mode == FogMode::kMedium ? fog.extinction_per_m.max_value() : 0.0;
}

double fog_cutoff_column_m(const FogParams& fog) {
  const double k = fog_max_extinction_per_m(fog);
  if (fog.max_opacity >= 1.0 || !(k > 0.0)) return std::numeric_limits<double>::infinity();
  if (fog.max_opacity <= 0.0) return 0.0;
  return -std::log1p(-fog.max_opacity) / k;
}

}  // namespace atmosphere
