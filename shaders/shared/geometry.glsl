// geometry.glsl -- safe helpers and ray/sphere geometry in (r, mu).
//
// The files in shaders/shared/ are the maths the GPU runs, written once: each is
// GLSL 330 core AND C++17 with GLM. The passes include them after their `#version`
// line, and the library compiles them as C++ (atmosphere/src/shader_functions.h,
// through the prelude glsl_cpp.h) for its CPU table build, its CPU march and its
// unit tests, so the CPU and the GPU run the same function bodies. Rules for
// editing them, so that both compilers accept them:
//  - float literals always carry the `f` suffix (1.0f): GLSL 330 accepts it, and
//    in C++ an unsuffixed 1.0 is a double (GLM's vec * double does not compile);
//  - convert explicitly: float(i), int(x); no implicit int <-> float mixing;
//  - parameters are IN(T) / OUT(T) / INOUT(T) (defined in params.glsl for GLSL
//    and in glsl_cpp.h for C++); no array parameters, no constructors of structs (fill
//    an OUT struct member by member), no `const` locals with run-time
//    initialisers (GLSL 330 forbids them);
//  - the only texture type is sampler2DArray and the only texture call is
//    texture(sampler, vec3(uv, layer)); glsl_cpp.h emulates both with GL_LINEAR
//    and CLAMP_TO_EDGE semantics;
//  - every function is pure: it reads its arguments only;
//  - each file has an include guard and #includes what it uses (the library's
//    shader assembler splices a file once; C++ resolves the includes itself).
//
// Units: lengths in metres, angles in radians, coefficients in m^-1 at density 1,
// irradiance in W m^-2 nm^-1, radiance in W m^-2 sr^-1 nm^-1. A point is given
// planet-relative by its radius r (from the planet's centre) and a direction by mu,
// the cosine of its angle to the local zenith (1 up, 0 horizontal, -1 down).
#ifndef ATMOSPHERE_GEOMETRY_GLSL
#define ATMOSPHERE_GEOMETRY_GLSL

#include "params.glsl"

// ---------------------------------------------------------------------------
// Safe helpers
// ---------------------------------------------------------------------------

float clamp_cosine(float mu) { return clamp(mu, -1.0f, 1.0f); }
float safe_sqrt(float a) { return sqrt(max(a, 0.0f)); }
float clamp_distance(float d) { return max(d, 0.0f); }
// Radii are kept inside the atmosphere's shell: a point rounded a fraction of a
// millimetre below the ground is on the ground.
float clamp_radius(IN(AtmosphereParameters) atmosphere, float r) {
  return clamp(r, atmosphere.bottom_radius, atmosphere.top_radius);
}

// ---------------------------------------------------------------------------
// Ray / sphere in (r, mu)
// ---------------------------------------------------------------------------
// The ray x(t) = r * zenith + t * dir has radius^2 r^2 + 2 r mu t + t^2, so it
// meets the sphere of radius R where t^2 + 2 r mu t + (r^2 - R^2) = 0:
//   t = -r mu +- sqrt(D),  D = (r mu)^2 - (r^2 - R^2) = (r mu)^2 + (R - r)(R + r).
// In float, r^2 - R^2 would lose everything below ~0.5 m^2 * 2^22 (kilometres for a
// grazing ray), so the difference of squares is always formed as the product
// (R - r)(R + r) of an exactly computed difference and a sum. The root that would
// cancel (-r mu + sqrt(D) with r mu ~ sqrt(D)) is taken from the other root through
// t1 t2 = r^2 - R^2 (the stable quadratic formula).

// Distance from r <= top along mu to the top boundary (the far root, >= 0).
float distance_to_top_atmosphere_boundary(IN(AtmosphereParameters) atmosphere, float r,
                                          float mu) {
  float top_minus_r = max(atmosphere.top_radius - r, 0.0f);
  float c = top_minus_r * (atmosphere.top_radius + r);  // R^2 - r^2 >= 0
  float rmu = r * mu;
  float sqrt_d = safe_sqrt(rmu * rmu + c);
  // mu >= 0: -r mu + sqrt(D) cancels; use c / (r mu + sqrt(D)) instead.
  float d = rmu >= 0.0f ? c / max(rmu + sqrt_d, 1e-30f) : sqrt_d - rmu;
  return clamp_distance(d);
}

// Whether the ray from r >= bottom along mu meets the ground: it must point down
// and its line must come within the ground sphere: (r mu)^2 >= r^2 - bottom^2.
bool ray_intersects_ground(IN(AtmosphereParameters) atmosphere, float r, float mu) {
  float rmu = r * mu;
  float c = max(r - atmosphere.bottom_radius, 0.0f) * (r + atmosphere.bottom_radius);
  return mu < 0.0f && rmu * rmu >= c;
}

// Distance to the ground (the near root) for a ray that meets it; 0 at the ground.
// -r mu - sqrt(D) cancels when r is close to the ground, so the near root is
// c / (-r mu + sqrt(D)) with c = r^2 - bottom^2 = (r - bottom)(r + bottom).
float distance_to_bottom_atmosphere_boundary(IN(AtmosphereParameters) atmosphere, float r,
                                             float mu) {
  float c = max(r - atmosphere.bottom_radius, 0.0f) * (r + atmosphere.bottom_radius);
  float rmu = r * mu;
  float sqrt_d = safe_sqrt(rmu * rmu - c);
  return clamp_distance(c / max(sqrt_d - rmu, 1e-30f));
}

// Distance to where the ray leaves the atmosphere: the ground if it meets it,
// otherwise the top.
float distance_to_nearest_atmosphere_boundary(IN(AtmosphereParameters) atmosphere, float r,
                                              float mu, bool ray_r_mu_intersects_ground) {
  return ray_r_mu_intersects_ground
             ? distance_to_bottom_atmosphere_boundary(atmosphere, r, mu)
             : distance_to_top_atmosphere_boundary(atmosphere, r, mu);
}

// The radius at distance d along the ray from (r, mu):
//   r_d^2 = r^2 + d (2 r mu + d).
// Written as r_d = r + d (2 r mu + d) / (r + r_d): the correction is computed to
// float relative precision and the only large rounding left is the final one of
// r_d itself (0.25 m at the Earth's radius), where sqrt(r^2 + ...) would add the
// rounding of r^2 (another ~0.2 m) on top. The r_d in the denominator is
// formed from the perigee instead, r_d^2 = r^2 (1 - mu)(1 + mu) + (d + r mu)^2,
// a sum of two non-negative terms (1 - mu and 1 + mu are exact in float near
// +-1): r^2 + delta would cancel near the perigee of a long ray whose lowest
// point is far below its start (a 1 km planet seen from 5000 km: r^2 + delta ~
// 3e6 m^2 from terms of 2.5e13, so the denominator, and r_d, erred by a
// kilometre).
float get_radius_at_distance_estimate(float r, float mu, float d) {
  float along = d + r * mu;  // the signed distance past the perigee
  return safe_sqrt(r * r * ((1.0f - mu) * (1.0f + mu)) + along * along);
}

float radius_at_distance(float r, float mu, float d) {
  float delta = d * (2.0f * r * mu + d);
  float r_d0 = get_radius_at_distance_estimate(r, mu, d);
  return r + delta / max(r + r_d0, 1e-30f);
}

// The cosine at distance d along the ray from (r, mu) of the angle between a
// direction whose cosine at the start is mu_dir and the local zenith, for a
// direction making cosine nu_dir with the ray: (r mu_dir + d nu_dir) / r_d. With
// mu_dir = mu, nu_dir = 1 it is the ray's own zenith cosine; with mu_dir = mu_s,
// nu_dir = nu it is the sun's.
float cosine_at_distance(float r, float mu_dir, float nu_dir, float d, float r_d) {
  return clamp_cosine((r * mu_dir + d * nu_dir) / max(r_d, 1e-30f));
}

// If the point at r is above the top of the atmosphere, moves it along the ray to
// where the ray enters the atmosphere: r becomes top_radius, mu the ray's zenith
// cosine there, and `offset` the distance moved. Returns false (nothing changed,
// offset 0) if the ray misses the atmosphere; true otherwise (also when r was
// already inside).
bool move_to_top_atmosphere_boundary(IN(AtmosphereParameters) atmosphere, INOUT(float) r,
                                     INOUT(float) mu, OUT(float) offset) {
  offset = 0.0f;
  if (r <= atmosphere.top_radius) return true;
  float rmu = r * mu;
  // D = (r mu)^2 - (r - top)(r + top); the near root is -r mu - sqrt(D).
  float c = (r - atmosphere.top_radius) * (r + atmosphere.top_radius);
  float d_disc = rmu * rmu - c;
  if (mu >= 0.0f || d_disc < 0.0f) return false;
  float t = c / max(-rmu + sqrt(d_disc), 1e-30f);
  float new_mu = clamp_cosine((rmu + t) / atmosphere.top_radius);
  offset = t;
  r = atmosphere.top_radius;
  mu = new_mu;
  return true;
}

// The altitude at distance d along the ray from (r, mu) at altitude h = r -
// bottom (given exactly, not as the float difference of two radii, which rounds
// to 0.5 m at the Earth's radius): h + d (2 r mu + d) / (r + r_d), the increment
// to float relative precision. Height fog with a scale height of tens of metres
// needs this; the atmosphere's kilometres do not mind either way.
float altitude_at_distance(float h, float r, float mu, float d) {
  float delta = d * (2.0f * r * mu + d);
  float r_d0 = get_radius_at_distance_estimate(r, mu, d);
  return h + delta / max(r + r_d0, 1e-30f);
}

#endif  // ATMOSPHERE_GEOMETRY_GLSL
