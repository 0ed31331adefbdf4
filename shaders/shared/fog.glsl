// fog.glsl -- fog (atmosphere/fog.h): the OpenGL fixed-function fog factor, and
// the column density of the fog medium along a ray in closed form.
// Rules of the shared source: see geometry.glsl.
#ifndef ATMOSPHERE_FOG_GLSL
#define ATMOSPHERE_FOG_GLSL

#include "geometry.glsl"
#include "media.glsl"

// ---------------------------------------------------------------------------
// OpenGL fog (the OpenGL 2.1 specification, section 3.10)
// ---------------------------------------------------------------------------

// The fog factor f of the GL modes for a fragment at distance c (m): LINEAR
// (end - c) / (end - start), EXP exp(-density c), EXP2 exp(-(density c)^2),
// clamped to [0, 1]; 1 (no fog) for the other modes. Validation keeps start !=
// end.
float get_gl_fog_factor(IN(FogParameters) fog, float c) {
  float f = 1.0f;
  if (fog.mode == kFogLinear) {
    f = (fog.end - c) / (fog.end - fog.start);
  } else if (fog.mode == kFogExp) {
    f = exp(-fog.density * c);
  } else if (fog.mode == kFogExp2) {
    float x = fog.density * c;
    f = exp(-x * x);
  }
  return clamp(f, 0.0f, 1.0f);
}

// The GL fog distance c of a scene point at `distance` (m) along a view ray
// whose direction makes cosine `forward_cosine` with the camera's forward axis:
// the radial distance, or the eye-plane depth (GL's eye-space -z).
float get_gl_fog_distance(IN(FogParameters) fog, float distance, float forward_cosine) {
  return fog.distance == kFogRadial ? distance : distance * forward_cosine;
}

// ---------------------------------------------------------------------------
// The fog medium's column density along a ray, in closed form
// ---------------------------------------------------------------------------
// A constant profile's column over a length is the length. An exponential one,
// exp(-h / H) with h the altitude above the ground, has no closed form along a
// straight ray on a sphere, but fog's scale height H (tens to hundreds of
// metres) is tiny against the planet's radius, and near its lowest point a ray's
// altitude is a parabola: from radius r_0, altitude h_0, zenith cosine mu_0 >= 0
// (moving up),
//   h(s) = h_0 + mu_0 s + (1 - mu_0^2) s^2 / (2 r_0) - mu_0 (1 - mu_0^2) s^3 / (2 r_0^2) + ...
// Keeping the parabola, the column over [0, l] is exp(-h_0 / H) J(b, a, l) with
//   J = integral_0^l exp(-(b s + a s^2)) ds,  b = mu_0 / H,  a = (1 - mu_0^2) / (2 r_0 H),
// which is an error function: completing the square, with z0 = b / (2 sqrt(a)),
// z1 = z0 + sqrt(a) l and E = b l + a l^2 (the exponent at the end),
//   J = sqrt(pi) / (2 sqrt(a)) (erfcx(z0) - exp(-E) erfcx(z1)),  erfcx(z) = exp(z^2) erfc(z).
// The cubic term left out changes h by at most mu_0 (1 - mu_0^2) s^3 / (2 r_0^2):
// where the fog's density matters (s up to ~20 H / mu_0 or ~sqrt(2 r_0 H) 5),
// a relative error of the column below ~1e-4 for H <= 1 km (the tests bound it
// for each ray). A ray is split at its lowest point (its perigee), so that each
// part rises from its lower end, as the march and the table build do.
//
// Evaluated in three regimes, so that float never cancels or overflows:
//  - E <= 1/2, the ray barely changes height (horizontal near the perigee, or
//    short): the two erfcx terms would nearly cancel, so J is integrated by
//    4-point Gauss-Legendre, exact for polynomials of degree 7: the integrand is
//    exp of a quadratic whose range is <= 1/2, and the rule errs by < 1e-7 of J;
//  - z0 < 1 (a ray within ~a few degrees of horizontal at its lower end): the
//    formula above, with E > 1/2 so the difference keeps at least 39% of its
//    first term (at most 1.3 bits lost);
//  - z0 >= 1 (steeper, down to vertical, where sqrt(a) -> 0 and z0 -> inf): the
//    same formula written with G(z) = sqrt(pi) z erfcx(z) -> 1, which carries no
//    1 / sqrt(a): J = G(z0) / b - exp(-E) G(z1) / (b + 2 a l); for a vertical ray
//    it is (1 - exp(-b l)) / b exactly.

// The polynomial of erfcx's approximation below, in t = 1 / (1 + z / 2).
float get_erfcx_exponent(float t) {
  return -1.26551223f +
         t * (1.00002368f +
              t * (0.37409196f +
                   t * (0.09678418f +
                        t * (-0.18628806f +
                             t * (0.27886807f +
                                  t * (-1.13520398f +
                                       t * (1.48851587f +
                                            t * (-0.82215223f + t * 0.17087277f))))))));
}

// erfcx(z) = exp(z^2) erfc(z) for z >= 0: t exp(P(t)), t = 1 / (1 + z / 2), the
// Chebyshev fit of Press et al., Numerical Recipes (2nd ed., section 6.2,
// `erfcc`), whose fractional error is below 1.2e-7 for every z >= 0 (measured in
// tests/test_fog.cpp against the C library's erfc).
float erfcx_nonnegative(float z) {
  float t = 1.0f / (1.0f + 0.5f * z);
  return t * exp(get_erfcx_exponent(t));
}

// G(z) = sqrt(pi) z erfcx(z) for z >= 1, given as w = 1 / z in [0, 1] (w = 0 is
// z = inf, where G = 1): z t = 2 / (1 + 2 w) and t = 2 w / (1 + 2 w).
float erfcx_times_z_of_reciprocal(float w) {
  float t = 2.0f * w / (1.0f + 2.0f * w);
  return sqrt(kPi) * 2.0f / (1.0f + 2.0f * w) * exp(get_erfcx_exponent(t));
}

// J(b, a, l) = integral_0^l exp(-(b s + a s^2)) ds for b, a, l >= 0 (m): see above.
float integrate_exponential_of_quadratic(float b, float a, float l) {
  float e = l * (b + a * l);
  if (e <= 0.5f) {
    // Gauss-Legendre on [0, l]: nodes (1 +- x_k) / 2, weights w_k / 2.
    float x1 = 0.3399810436f;
    float x2 = 0.8611363116f;
    float w1 = 0.6521451549f;
    float w2 = 0.3478548451f;
    float sum = 0.0f;
    for (int k = 0; k < 4; ++k) {
      float x = k == 0 ? -x2 : (k == 1 ? -x1 : (k == 2 ? x1 : x2));
      float w = (k == 0 || k == 3) ? w2 : w1;
      float s = 0.5f * l * (1.0f + x);
      sum += w * exp(-s * (b + a * s));
    }
    return 0.5f * l * sum;
  }
  float sqrt_a = sqrt(a);
  if (b < 2.0f * sqrt_a) {
    float z0 = b / (2.0f * sqrt_a);
    float z1 = z0 + sqrt_a * l;
    return sqrt(kPi) / (2.0f * sqrt_a) * (erfcx_nonnegative(z0) - exp(-e) * erfcx_nonnegative(z1));
  }
  // b >= 2 sqrt(a) > 0 or sqrt(a) = 0 < b: 1 / z0 = 2 sqrt(a) / b, 1 / z1 = 2 sqrt(a) / (b + 2 a l).
  float b1 = b + 2.0f * a * l;
  return erfcx_times_z_of_reciprocal(2.0f * sqrt_a / b) / b -
         exp(-e) * erfcx_times_z_of_reciprocal(2.0f * sqrt_a / b1) / b1;
}

// The column over [0, l] of a ray rising from its lower end: radius r0,
// altitude h0 (m), zenith cosine mu0 >= 0.
float get_fog_column_of_rising_part(float scale_height, float r0, float h0, float mu0, float l) {
  float b = mu0 / scale_height;
  float a = (1.0f - mu0) * (1.0f + mu0) / (2.0f * r0 * scale_height);
  return exp(-max(h0, 0.0f) / scale_height) * integrate_exponential_of_quadratic(b, a, l);
}

// The fog's column density (m: the integral of its relative density) along the
// ray from radius r, altitude h (exact, see altitude_at_distance), zenith cosine
// mu, over [0, length]. The ray must stay above the ground (as view rays clipped
// to it and shadow rays that do not meet it do).
float get_fog_column(IN(DensityProfile) profile, float r, float h, float mu, float length) {
  if (length <= 0.0f) return 0.0f;
  if (profile.type != kDensityExponential) return length;
  float scale_height = profile.scale_height;
  float t_p = -r * mu;
  if (t_p <= 0.0f) return get_fog_column_of_rising_part(scale_height, r, h, max(mu, 0.0f), length);
  if (t_p >= length) {
    // Descending all the way: the lower end is the far one, looking back up.
    float r_e = radius_at_distance(r, mu, length);
    float h_e = altitude_at_distance(h, r, mu, length);
    float mu_e = cosine_at_distance(r, mu, 1.0f, length, r_e);
    return get_fog_column_of_rising_part(scale_height, r_e, h_e, max(-mu_e, 0.0f), length);
  }
  // Both ways from the perigee, at radius r sqrt(1 - mu^2) and altitude
  // h - (r mu)^2 / (r + r_p) (r_p^2 - r^2 = -(r mu)^2, as a product).
  float r_p = r * safe_sqrt((1.0f - mu) * (1.0f + mu));
  float h_p = h - t_p * t_p / (r + r_p);
  return get_fog_column_of_rising_part(scale_height, r_p, h_p, 0.0f, t_p) +
         get_fog_column_of_rising_part(scale_height, r_p, h_p, 0.0f, length - t_p);
}

#endif  // ATMOSPHERE_FOG_GLSL
