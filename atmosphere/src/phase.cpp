#include "atmosphere/phase.h"

#include <cmath>

#include "atmosphere/units.h"

namespace atmosphere {

double isotropic_phase() noexcept { return 1.0 / (4.0 * kPi); }

double rayleigh_phase(double cos_theta) noexcept {
  return 3.0 / (16.0 * kPi) * (1.0 + cos_theta * cos_theta);
}

double henyey_greenstein_phase(double g, double cos_theta) noexcept {
  const double denominator = 1.0 + g * g - 2.0 * g * cos_theta;
  return (1.0 - g * g) / (4.0 * kPi * denominator * std::sqrt(denominator));
}

double cornette_shanks_phase(double g, double cos_theta) noexcept {
  const double denominator = 1.0 + g * g - 2.0 * g * cos_theta;
  return 3.0 / (8.0 * kPi) * (1.0 - g * g) * (1.0 + cos_theta * cos_theta) /
         ((2.0 + g * g) * denominator * std::sqrt(denominator));
}

}  // namespace atmosphere
