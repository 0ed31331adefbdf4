// Exact sampling of the phase functions of phase.h, for the path tracer. Each
// sampler returns cos theta, theta the scattering angle between the incident
// light's direction of travel and the scattered direction (phase.h's
// convention), distributed with density 2 pi p(cos theta) on [-1, 1]. A path
// traced from the camera goes against the light: at a vertex where the path
// travels along d, the next direction w (toward where the light comes from)
// has w . d = cos theta.
#pragma once

#include <glm/vec3.hpp>

#include "random.h"

namespace atmosphere::detail {

// Rayleigh, 3/(16 pi) (1 + mu^2): the CDF (mu^3 + 3 mu + 4) / 8 = u inverted in
// closed form (Cardano; the cubic has one real root), for u in [0, 1].
double sample_rayleigh_cosine(double u);
// Henyey-Greenstein with asymmetry g in (-1, 1): its CDF inverted analytically,
// for u in [0, 1].
double sample_henyey_greenstein_cosine(double g, double u);
// Cornette-Shanks with parameter g: rejection from Henyey-Greenstein with the
// same g. The ratio p_CS / p_HG = 3 (1 + mu^2) / (2 (2 + g^2)) is at most
// 3 / (2 + g^2), so a candidate is accepted with probability (1 + mu^2) / 2
// (at least 1/2; the mean acceptance is 2/3 or more).
double sample_cornette_shanks_cosine(double g, CounterRng& rng);

// The unit direction at cosine `cos_theta` to unit `axis`, at azimuth
// 2 pi u around it (any fixed orthonormal frame around the axis).
glm::dvec3 direction_around(const glm::dvec3& axis, double cos_theta, double u);

}  // namespace atmosphere::detail
