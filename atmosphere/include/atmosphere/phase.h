// Phase functions p(cos theta), in sr^-1, each normalised so that its integral
// over the sphere is 1; theta is the scattering angle between the incident light's
// direction of travel and the scattered direction (cos theta = 1: forward).
#pragma once

namespace atmosphere {

double isotropic_phase();
double rayleigh_phase(double cos_theta);
// Henyey-Greenstein; g in (-1, 1) is the mean cosine of the scattering angle.
double henyey_greenstein_phase(double g, double cos_theta);
// Cornette-Shanks (1992): an HG variant with a Rayleigh-like (1 + cos^2) factor,
// renormalised; its mean cosine is not g.
double cornette_shanks_phase(double g, double cos_theta);

}  // namespace atmosphere
