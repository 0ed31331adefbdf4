// Phase functions p(cos theta), in sr^-1, each normalised so that its integral
// over the sphere is 1; theta is the scattering angle between the incident light's
// direction of travel and the scattered direction (cos theta = 1: forward).
#pragma once

namespace atmosphere {

// 1 / (4 pi).
double isotropic_phase() noexcept;
// 3 / (16 pi) (1 + cos^2 theta).
double rayleigh_phase(double cos_theta) noexcept;
// Henyey-Greenstein; g in (-1, 1) is the mean cosine of the scattering angle.
double henyey_greenstein_phase(double g, double cos_theta) noexcept;
// Cornette-Shanks (1992): an HG variant with a Rayleigh-like (1 + cos^2) factor,
// renormalised; its mean cosine is not g.
double cornette_shanks_phase(double g, double cos_theta) noexcept;

}  // namespace atmosphere
