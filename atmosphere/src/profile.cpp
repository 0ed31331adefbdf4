#include "atmosphere/profile.h"

#include <algorithm>
#include <cmath>

namespace atmosphere {

DensityProfile DensityProfile::exponential(double scale_height_m) {
  DensityProfile p;
  p.type = Type::kExponential;
  p.scale_height_m = scale_height_m;
  return p;
}

DensityProfile DensityProfile::tent(double center_m, double half_width_m) {
  DensityProfile p;
  p.type = Type::kTent;
  p.center_m = center_m;
  p.half_width_m = half_width_m;
  return p;
}

DensityProfile DensityProfile::constant() { return DensityProfile{}; }

double density(const DensityProfile& profile, double altitude_m) {
  const double h = std::max(altitude_m, 0.0);
  switch (profile.type) {
    case DensityProfile::Type::kExponential:
      return std::exp(-h / profile.scale_height_m);
    case DensityProfile::Type::kTent:
      return std::max(0.0, 1.0 - std::abs(h - profile.center_m) / profile.half_width_m);
    case DensityProfile::Type::kConstant:
      return 1.0;
  }
  return 0.0;
}

double max_density(const DensityProfile& profile, double thickness_m) {
  switch (profile.type) {
    case DensityProfile::Type::kExponential:
      // exp(-h / H) falls from the ground for H > 0 (validate() requires it) and
      // rises toward the top for H < 0.
      return std::max(density(profile, 0.0), density(profile, thickness_m));
    case DensityProfile::Type::kTent:
      return density(profile, std::clamp(profile.center_m, 0.0, std::max(thickness_m, 0.0)));
    case DensityProfile::Type::kConstant:
      return 1.0;
  }
  return 0.0;
}

}  // namespace atmosphere
