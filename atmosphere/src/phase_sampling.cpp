#include "phase_sampling.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "atmosphere/units.h"

namespace atmosphere::detail {

double sample_rayleigh_cosine(double u) {
  // mu^3 + 3 mu = z with z = 8 u - 4 in [-4, 4]. With A = cbrt(z/2 + sqrt(z^2/4 + 1))
  // the root is A - 1/A (the two cube roots of Cardano's formula multiply to -1).
  // The root is odd in z; A is formed from |z| so that nothing cancels.
  const double z = 8.0 * u - 4.0;
  const double h = 0.5 * std::abs(z);
  const double a = std::cbrt(h + std::sqrt(h * h + 1.0));
  const double mu = a - 1.0 / a;
  return std::clamp(z < 0.0 ? -mu : mu, -1.0, 1.0);
}

double sample_henyey_greenstein_cosine(double g, double u) {
  // F(mu) = (1 - g^2) / (2 g) ((1 + g^2 - 2 g mu)^-1/2 - 1 / (1 + g)) = u gives
  // mu = (1 + g^2 - ((1 - g^2) / (1 - g + 2 g u))^2) / (2 g). Its rounding error
  // grows as 1/g; below |g| = 1e-8 the phase differs from the isotropic one by
  // less than 3e-8 relative and the isotropic inverse 2u - 1 is used.
  if (std::abs(g) < 1e-8) return 2.0 * u - 1.0;
  const double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u);
  return std::clamp((1.0 + g * g - s * s) / (2.0 * g), -1.0, 1.0);
}

double sample_cornette_shanks_cosine(double g, CounterRng& rng) {
  for (;;) {
    const double mu = sample_henyey_greenstein_cosine(g, rng.uniform());
    if (2.0 * rng.uniform() < 1.0 + mu * mu) return mu;
  }
}

glm::dvec3 direction_around(const glm::dvec3& axis, double cos_theta, double u) {
  // Duff et al. 2017's branchless orthonormal basis.
  const double sign = std::copysign(1.0, axis.z);
  const double a = -1.0 / (sign + axis.z);
  const double b = axis.x * axis.y * a;
  const glm::dvec3 t1(1.0 + sign * axis.x * axis.x * a, sign * b, -sign * axis.x);
  const glm::dvec3 t2(b, sign + axis.y * axis.y * a, -axis.y);
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  const double phi = 2.0 * kPi * u;
  return glm::normalize(sin_theta * (std::cos(phi) * t1 + std::sin(phi) * t2) + cos_theta * axis);
}

}  // namespace atmosphere::detail
