// atmosphere_functions.glsl -- the maths the GPU runs, written once.
//
// This file is GLSL 330 core AND C++17 with GLM: the sky shaders concatenate it
// after their `#version 330 core` line, and the library compiles it as C++
// (atmosphere/src/shader_functions.h, through the prelude glsl_cpp.h) for its
// CPU table build, its CPU sky and its unit tests, so the CPU and the GPU run the
// same function bodies. Rules for editing it, so that both compilers accept it:
//  - float literals always carry the `f` suffix (1.0f): GLSL 330 accepts it, and
//    in C++ an unsuffixed 1.0 is a double (GLM's vec * double does not compile);
//  - convert explicitly: float(i), int(x); no implicit int <-> float mixing;
//  - parameters are IN(T) / OUT(T) / INOUT(T) (defined below for GLSL and in
//    glsl_cpp.h for C++); no arrays, no constructors of structs, no `const`
//    locals with run-time initialisers (GLSL 330 forbids them);
//  - the only texture type is sampler2DArray and the only texture call is
//    texture(sampler, vec3(uv, layer)); glsl_cpp.h emulates both with GL_LINEAR
//    and CLAMP_TO_EDGE semantics;
//  - every function is pure: it reads its arguments only.
//
// Units: lengths in metres, angles in radians, coefficients in m^-1 at density 1,
// irradiance in W m^-2 nm^-1, radiance in W m^-2 sr^-1 nm^-1. A point is given
// planet-relative by its radius r (from the planet's centre) and a direction by mu,
// the cosine of its angle to the local zenith (1 up, 0 horizontal, -1 down).
//
// Wavelengths come in BANDS of four (one vec4 lane per wavelength). The RGB mode
// is one band (680, 550, 440 nm in lanes 0, 1, 2; lane 3 zero); the spectral mode
// with N wavelengths uses ceil(N / 4) bands, wavelengths 4k..4k+3 in band k, unused
// lanes zero. The transmittance table is one texture layer per band.

#ifndef ATMOSPHERE_CPP
#define IN(x) const in x
#define OUT(x) out x
#define INOUT(x) inout x
#endif

const float kPi = 3.14159265358979f;

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------

// Relative number density of a medium against altitude h above the ground:
//   type 0 exponential  exp(-h / scale_height)
//   type 1 tent         max(0, 1 - |h - center| / half_width)  (ozone)
//   type 2 constant     1
// The result is clamped to [0, 1]; negative altitudes count as the ground.
struct DensityProfile {
  int type;
  float scale_height;  // m, > 0 (exponential)
  float center;        // m (tent)
  float half_width;    // m, > 0 (tent)
};

// What does not depend on wavelength.
struct AtmosphereParameters {
  float bottom_radius;  // planet radius, m
  float top_radius;     // top of the atmosphere, m (> bottom_radius)
  DensityProfile rayleigh_density;
  DensityProfile mie_density;
  DensityProfile ozone_density;
  int mie_phase_model;  // 0 Henyey-Greenstein, 1 Cornette-Shanks
  float mie_g;          // asymmetry parameter, |g| < 1
  float sun_angular_radius;  // rad
  // The transmittance table's size in texels (for the half-texel mapping).
  int transmittance_width;
  int transmittance_height;
};

// One band of up to four wavelengths: coefficients at density 1 (m^-1), the
// solar irradiance at the top of the atmosphere and the ground's Lambertian
// albedo. Unused lanes are zero.
struct AtmosphereBand {
  vec4 rayleigh_scattering;  // extinction = scattering (no absorption)
  vec4 mie_scattering;
  vec4 mie_extinction;       // scattering + absorption
  vec4 ozone_absorption;     // extinction = absorption (no scattering)
  vec4 solar_irradiance;     // W m^-2 nm^-1
  vec4 ground_albedo;        // [0, 1]
};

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
// rounding of r^2 (another ~0.2 m) on top.
float radius_at_distance(float r, float mu, float d) {
  float delta = d * (2.0f * r * mu + d);
  float r_d0 = safe_sqrt(r * r + delta);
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

// ---------------------------------------------------------------------------
// Density profiles
// ---------------------------------------------------------------------------

float get_profile_density(IN(DensityProfile) profile, float altitude) {
  float h = max(altitude, 0.0f);
  float density = 1.0f;
  if (profile.type == 0) {
    density = exp(-h / profile.scale_height);
  } else if (profile.type == 1) {
    density = 1.0f - abs(h - profile.center) / profile.half_width;
  }
  return clamp(density, 0.0f, 1.0f);
}

// Relative densities (Rayleigh, Mie, ozone) at an altitude.
vec3 get_densities(IN(AtmosphereParameters) atmosphere, float altitude) {
  return vec3(get_profile_density(atmosphere.rayleigh_density, altitude),
              get_profile_density(atmosphere.mie_density, altitude),
              get_profile_density(atmosphere.ozone_density, altitude));
}

// Extinction coefficient (m^-1) of one band for relative densities rho.
vec4 get_extinction(IN(AtmosphereBand) band, vec3 rho) {
  return band.rayleigh_scattering * rho.x + band.mie_extinction * rho.y +
         band.ozone_absorption * rho.z;
}

// ---------------------------------------------------------------------------
// Phase functions, sr^-1, normalised to integrate to 1 over the sphere; nu is the
// cosine of the scattering angle (1: forward).
// ---------------------------------------------------------------------------

float isotropic_phase_function() { return 1.0f / (4.0f * kPi); }

// Rayleigh: dipole scattering by molecules, 3 / (16 pi) (1 + nu^2).
float rayleigh_phase_function(float nu) {
  return 3.0f / (16.0f * kPi) * (1.0f + nu * nu);
}

// Henyey-Greenstein: (1 - g^2) / (4 pi (1 + g^2 - 2 g nu)^(3/2)); g is its mean
// cosine.
float henyey_greenstein_phase_function(float g, float nu) {
  float denom = 1.0f + g * g - 2.0f * g * nu;
  return (1.0f - g * g) / (4.0f * kPi * denom * sqrt(denom));
}

// Cornette-Shanks (1992): HG with a Rayleigh-like (1 + nu^2) factor, normalised by
// 3 (1 - g^2) / (8 pi (2 + g^2)).
float cornette_shanks_phase_function(float g, float nu) {
  float k = 3.0f / (8.0f * kPi) * (1.0f - g * g) / (2.0f + g * g);
  float denom = 1.0f + g * g - 2.0f * g * nu;
  return k * (1.0f + nu * nu) / (denom * sqrt(denom));
}

float mie_phase_function(IN(AtmosphereParameters) atmosphere, float nu) {
  return atmosphere.mie_phase_model == 1
             ? cornette_shanks_phase_function(atmosphere.mie_g, nu)
             : henyey_greenstein_phase_function(atmosphere.mie_g, nu);
}

// ---------------------------------------------------------------------------
// Transmittance table mapping
// ---------------------------------------------------------------------------
// The table holds, for every (r, mu) whose ray does NOT meet the ground, the
// optical depth tau(r, mu) to the top of the atmosphere per wavelength (T =
// exp(-tau)). Rays that meet the ground are handled by the lookups below through
// the reversed ray, which never meets it.
//
// Why optical depth and not T: the hardware interpolates bilinearly, and the error
// of linear interpolation is h^2/8 times the second derivative. For T = exp(-tau)
// that is T (tau'^2 - tau''), so the relative error of T carries a tau'^2 term
// that is large exactly where the table matters most (low, grazing rays, where
// tau changes by several units across the horizon). Interpolating tau leaves only
// tau'' (measured in tests/benchmarks/bench_transmittance_table.cpp), and the
// ratio of two transmittances becomes the exact exp(tau_b - tau_a).
//
// The mapping is Bruneton 2017's. With H = sqrt(top^2 - bottom^2) (the distance
// to the top along the horizontal ray from the ground) and rho = sqrt(r^2 -
// bottom^2) (the distance to the horizon from r):
//   v = rho / H  (uniform in rho, so altitudes crowd near the ground, where the
//                 densities change fastest: h ~ rho^2 / (2 bottom)),
//   x_mu = (d - d_min) / (d_max - d_min), d the distance to the top along mu,
//        d_min = top - r (zenith), d_max = rho + H (the horizon ray).
// x_mu covers exactly the rays that do not meet the ground, from the zenith
// (x_mu = 0) to the horizon (x_mu = 1); no texels are spent on directions that
// never occur.
// Improvement over Bruneton: u = 1 - sqrt(1 - x_mu). Near the horizon, 1 - x_mu
// grows as rho_p^2, rho_p = sqrt(r_p^2 - bottom^2) for the ray's perigee radius
// r_p, i.e. linearly in the perigee's altitude h_p ~ rho_p^2 / (2 bottom), while
// tau falls like exp(-h_p / H_Mie) with H_Mie = 1.2 km: high up, a texel of x_mu
// spans ~0.5 km of perigee altitude and linear interpolation errs by ~2% of T. The
// square root makes u linear in rho_p at the horizon (as v is linear in rho), so a
// texel spans a few kilometres of rho_p against the ~120 km width of the grazing
// aerosol column, and costs only a factor 2 of resolution at the zenith, where tau
// is smooth. Measured on the same (r, mu) grid, 48 wavelengths, rays to the top:
// the max relative error of T falls from 1.9e-2 to 3.0e-3 at 256 x 64 and from
// 5.1e-3 to 6.7e-4 at 512 x 128 (atmosphere/transmittance_table.h has the sweep).
// Texel centres sit at (i + 0.5) / n, so a unit coordinate x in [0, 1] is mapped to
// 0.5 / n + x (1 - 1 / n): x = 0 and x = 1 then fall on the first and last texel
// centres, and GL_LINEAR never blends across the table's edges.

float get_texture_coord_from_unit_range(float x, int texture_size) {
  return 0.5f / float(texture_size) + x * (1.0f - 1.0f / float(texture_size));
}

float get_unit_range_from_texture_coord(float u, int texture_size) {
  return (u - 0.5f / float(texture_size)) / (1.0f - 1.0f / float(texture_size));
}

// sqrt(top^2 - bottom^2) and sqrt(r^2 - bottom^2) as products of a difference and
// a sum.
float get_horizon_distance_of_top(IN(AtmosphereParameters) atmosphere) {
  return sqrt((atmosphere.top_radius - atmosphere.bottom_radius) *
              (atmosphere.top_radius + atmosphere.bottom_radius));
}
float get_horizon_distance(IN(AtmosphereParameters) atmosphere, float r) {
  return safe_sqrt((r - atmosphere.bottom_radius) * (r + atmosphere.bottom_radius));
}

// (r, mu) -> (u, v) in the table (r in [bottom, top], mu at or above the horizon).
vec2 get_transmittance_texture_uv_from_r_mu(IN(AtmosphereParameters) atmosphere, float r,
                                            float mu) {
  float big_h = get_horizon_distance_of_top(atmosphere);
  float rho = get_horizon_distance(atmosphere, r);
  float d = distance_to_top_atmosphere_boundary(atmosphere, r, mu);
  float d_min = atmosphere.top_radius - r;
  float d_max = rho + big_h;
  float x_mu = clamp((d - d_min) / max(d_max - d_min, 1e-30f), 0.0f, 1.0f);
  float x_r = clamp(rho / big_h, 0.0f, 1.0f);
  float x_u = 1.0f - sqrt(1.0f - x_mu);
  return vec2(get_texture_coord_from_unit_range(x_u, atmosphere.transmittance_width),
              get_texture_coord_from_unit_range(x_r, atmosphere.transmittance_height));
}

// (u, v) -> (r, mu), the inverse of the above.
void get_r_mu_from_transmittance_texture_uv(IN(AtmosphereParameters) atmosphere, vec2 uv,
                                            OUT(float) r, OUT(float) mu) {
  float x_u = get_unit_range_from_texture_coord(uv.x, atmosphere.transmittance_width);
  float x_mu = 1.0f - (1.0f - x_u) * (1.0f - x_u);
  float x_r = get_unit_range_from_texture_coord(uv.y, atmosphere.transmittance_height);
  float big_h = get_horizon_distance_of_top(atmosphere);
  float rho = big_h * x_r;
  // r = sqrt(rho^2 + bottom^2), written as bottom + rho^2 / (sqrt(..) + bottom) so
  // that the altitude rho^2 / (r + bottom) is not lost to rounding.
  float r0 = sqrt(rho * rho + atmosphere.bottom_radius * atmosphere.bottom_radius);
  r = atmosphere.bottom_radius + rho * rho / (r0 + atmosphere.bottom_radius);
  float d_min = atmosphere.top_radius - r;
  float d_max = rho + big_h;
  float d = d_min + x_mu * (d_max - d_min);
  // From d^2 + 2 r mu d = top^2 - r^2 = H^2 - rho^2 = (H - rho)(H + rho).
  mu = d <= 0.0f ? 1.0f : clamp_cosine(((big_h - rho) * (big_h + rho) - d * d) / (2.0f * r * d));
}

// ---------------------------------------------------------------------------
// Building the table: optical depth to the top by quadrature
// ---------------------------------------------------------------------------
// Column densities (the integrals of the three relative densities, in m) along
// the ray from (r, mu) to the top of the atmosphere (the ray must not meet the
// ground). A grazing ray spends most of its optical depth around its lowest point
// (the perigee, at t_p = -r mu ahead when mu < 0), where the altitude is
// h ~ h_p + (t - t_p)^2 / (2 r): the aerosols' 1.2 km scale height becomes a
// bump ~100 km wide on a ray up to ~1800 km long. The ray is therefore split at
// its perigee, and each part [a, b] is integrated in s in [0, 1] with
// t = a + (b - a) s^2 measured away from the perigee (or from the start when the
// perigee is behind), which puts the nodes densest where the densities peak; the
// trapezoid rule in s then converges as 1/n^2 for every ray, grazing or not.
// `samples` is the number of intervals per part. Altitudes come from
// radius_at_distance, so they keep float relative precision.
vec3 integrate_column_density_part(IN(AtmosphereParameters) atmosphere, float r, float mu,
                                   float t_origin, float length_along, float direction,
                                   int samples) {
  vec3 sum = vec3(0.0f);
  float ds = 1.0f / float(samples);
  for (int i = 0; i <= samples; ++i) {
    float s = float(i) * ds;
    float t = t_origin + direction * length_along * s * s;
    float r_t = radius_at_distance(r, mu, t);
    vec3 rho = get_densities(atmosphere, r_t - atmosphere.bottom_radius);
    // dt/ds = 2 (b - a) s; trapezoid weights 1/2 at the ends.
    float weight = (i == 0 || i == samples) ? 0.5f : 1.0f;
    sum += rho * (weight * 2.0f * length_along * s);
  }
  return sum * ds;
}

vec3 compute_column_density_to_top_atmosphere_boundary(IN(AtmosphereParameters) atmosphere,
                                                       float r, float mu, int samples) {
  float d = distance_to_top_atmosphere_boundary(atmosphere, r, mu);
  float t_p = clamp(-r * mu, 0.0f, d);  // the perigee, or the start if behind
  vec3 column = integrate_column_density_part(atmosphere, r, mu, t_p, d - t_p, 1.0f, samples);
  if (t_p > 0.0f) {
    column += integrate_column_density_part(atmosphere, r, mu, t_p, t_p, -1.0f, samples);
  }
  return column;
}

vec4 compute_optical_depth_to_top_atmosphere_boundary(IN(AtmosphereParameters) atmosphere,
                                                      IN(AtmosphereBand) band, float r,
                                                      float mu, int samples) {
  return get_extinction(
      band, compute_column_density_to_top_atmosphere_boundary(atmosphere, r, mu, samples));
}

vec4 compute_transmittance_to_top_atmosphere_boundary(IN(AtmosphereParameters) atmosphere,
                                                      IN(AtmosphereBand) band, float r,
                                                      float mu, int samples) {
  return exp(-compute_optical_depth_to_top_atmosphere_boundary(atmosphere, band, r, mu, samples));
}

// The table value (optical depth, one vec4 per band) at texel (i + 0.5, j + 0.5),
// i.e. at gl_FragCoord.xy when the table is rendered on the GPU.
vec4 compute_transmittance_table_texel(IN(AtmosphereParameters) atmosphere,
                                       IN(AtmosphereBand) band, vec2 frag_coord, int samples) {
  float r;
  float mu;
  vec2 uv = frag_coord / vec2(float(atmosphere.transmittance_width),
                              float(atmosphere.transmittance_height));
  get_r_mu_from_transmittance_texture_uv(atmosphere, uv, r, mu);
  return compute_optical_depth_to_top_atmosphere_boundary(atmosphere, band, r, mu, samples);
}

// ---------------------------------------------------------------------------
// Table lookups
// ---------------------------------------------------------------------------

// Optical depth from (r, mu) to the top, for a ray that does not meet the ground.
vec4 get_optical_depth_to_top_atmosphere_boundary(IN(AtmosphereParameters) atmosphere,
                                                  IN(sampler2DArray) transmittance_texture,
                                                  int layer, float r, float mu) {
  vec2 uv = get_transmittance_texture_uv_from_r_mu(atmosphere, r, mu);
  return texture(transmittance_texture, vec3(uv, float(layer)));
}

vec4 get_transmittance_to_top_atmosphere_boundary(IN(AtmosphereParameters) atmosphere,
                                                  IN(sampler2DArray) transmittance_texture,
                                                  int layer, float r, float mu) {
  return exp(-get_optical_depth_to_top_atmosphere_boundary(atmosphere, transmittance_texture,
                                                           layer, r, mu));
}

// Transmittance between the point at (r, mu) and the point at distance d along
// its ray. tau(a -> b) = tau(a -> top) - tau(b -> top) for a ray that does not
// meet the ground. One that does never reaches the top, so both points look
// backwards along it instead (zenith cosines -mu, -mu_d): the reversed ray from
// the far point passes the near one and leaves through the top without meeting
// the ground, and tau(a -> b) = tau(b -> top, reversed) - tau(a -> top, reversed).
// The difference is clamped at 0 (T <= 1) against interpolation noise.
vec4 get_transmittance(IN(AtmosphereParameters) atmosphere,
                       IN(sampler2DArray) transmittance_texture, int layer, float r, float mu,
                       float d, bool ray_r_mu_intersects_ground) {
  float r_d = clamp_radius(atmosphere, radius_at_distance(r, mu, d));
  float mu_d = cosine_at_distance(r, mu, 1.0f, d, r_d);
  vec4 tau;
  if (ray_r_mu_intersects_ground) {
    tau = get_optical_depth_to_top_atmosphere_boundary(atmosphere, transmittance_texture, layer,
                                                       r_d, -mu_d) -
          get_optical_depth_to_top_atmosphere_boundary(atmosphere, transmittance_texture, layer,
                                                       r, -mu);
  } else {
    tau = get_optical_depth_to_top_atmosphere_boundary(atmosphere, transmittance_texture, layer,
                                                       r, mu) -
          get_optical_depth_to_top_atmosphere_boundary(atmosphere, transmittance_texture, layer,
                                                       r_d, mu_d);
  }
  return exp(-max(tau, vec4(0.0f)));
}

// Transmittance along the whole ray from (r, mu) to where it leaves the
// atmosphere: the top, or the ground for a ray that meets it.
vec4 get_transmittance_to_nearest_atmosphere_boundary(IN(AtmosphereParameters) atmosphere,
                                                      IN(sampler2DArray) transmittance_texture,
                                                      int layer, float r, float mu) {
  if (!ray_intersects_ground(atmosphere, r, mu)) {
    return get_transmittance_to_top_atmosphere_boundary(atmosphere, transmittance_texture, layer,
                                                        r, mu);
  }
  float d = distance_to_bottom_atmosphere_boundary(atmosphere, r, mu);
  return get_transmittance(atmosphere, transmittance_texture, layer, r, mu, d, true);
}

// The fraction of the sun's disk above the horizon seen from radius r, for a sun
// at zenith cosine mu_s. The horizon's zenith cosine is cos_h = -rho / r (rho as
// above), with sin_h = bottom / r; near it, an angle e above the horizon changes mu
// by sin_h e, so the disk's centre is x = (mu_s - cos_h) / (sin_h alpha) disk
// radii above the horizon. The visible part of a uniform disk cut by a straight
// line x radii from its centre is the circular segment
//   f(x) = 1/2 + (x sqrt(1 - x^2) + asin(x)) / pi,  x clamped to [-1, 1].
float get_sun_visible_fraction(IN(AtmosphereParameters) atmosphere, float r, float mu_s) {
  float sin_h = atmosphere.bottom_radius / r;
  float cos_h = -get_horizon_distance(atmosphere, r) / r;
  float x = (mu_s - cos_h) / (sin_h * atmosphere.sun_angular_radius);
  // Exactly 1 or 0 off the horizon (asin(1) need not round to pi / 2 on a GPU).
  if (x >= 1.0f) return 1.0f;
  if (x <= -1.0f) return 0.0f;
  return clamp(0.5f + (x * sqrt(1.0f - x * x) + asin(x)) / kPi, 0.0f, 1.0f);
}

// Transmittance of sunlight to the point at radius r, sun at zenith cosine mu_s:
// the table's transmittance to the top times the visible part of the disk (the
// table is clamped at the horizon, where the fraction already is 0).
vec4 get_transmittance_to_sun(IN(AtmosphereParameters) atmosphere,
                              IN(sampler2DArray) transmittance_texture, int layer, float r,
                              float mu_s) {
  float fraction = get_sun_visible_fraction(atmosphere, r, mu_s);
  if (fraction <= 0.0f) return vec4(0.0f);
  return get_transmittance_to_top_atmosphere_boundary(atmosphere, transmittance_texture, layer,
                                                      r, mu_s) *
         fraction;
}

// ---------------------------------------------------------------------------
// Single scattering
// ---------------------------------------------------------------------------
// Along the view ray from (r, mu) over [0, ray_length], sunlight (sun zenith cosine
// mu_s at the camera, cosine nu between the view direction and the sun direction)
// is scattered toward the camera at every point x_t:
//   L = E_sun * integral_0^ray_length T(x_0, x_t) T_sun(x_t)
//         (beta_R rho_R(x_t) p_R(nu) + beta_M rho_M(x_t) p_M(nu)) dt.
// The sun's cosine at x_t is (r mu_s + t nu) / r_t. T_sun comes from the table
// (with the sun-disk fraction, which darkens the planet's shadow smoothly), or,
// with shadow_march, from a numerical march of the shadow ray to the top with
// `shadow_samples` intervals (zero sunlight where the shadow ray meets the planet,
// as the reference does): the comparison mode. T(x_0, x_t) comes from the table.
// The integral uses the trapezoid rule with `samples` intervals. Outputs, per
// lane: the Rayleigh and Mie in-scattered radiance, already multiplied by their
// phase functions and the solar irradiance (W m^-2 sr^-1 nm^-1).
void compute_single_scattering(IN(AtmosphereParameters) atmosphere, IN(AtmosphereBand) band,
                               IN(sampler2DArray) transmittance_texture, int layer, float r,
                               float mu, float mu_s, float nu, float ray_length, int samples,
                               bool shadow_march, int shadow_samples, OUT(vec4) rayleigh,
                               OUT(vec4) mie) {
  bool ground = ray_intersects_ground(atmosphere, r, mu);
  float dt = max(ray_length, 0.0f) / float(samples);
  vec4 rayleigh_sum = vec4(0.0f);
  vec4 mie_sum = vec4(0.0f);
  for (int i = 0; i <= samples; ++i) {
    float t = float(i) * dt;
    float r_t = clamp_radius(atmosphere, radius_at_distance(r, mu, t));
    float mu_s_t = cosine_at_distance(r, mu_s, nu, t, r_t);
    vec4 sun;
    if (shadow_march) {
      sun = ray_intersects_ground(atmosphere, r_t, mu_s_t)
                ? vec4(0.0f)
                : compute_transmittance_to_top_atmosphere_boundary(atmosphere, band, r_t, mu_s_t,
                                                                   shadow_samples);
    } else {
      sun = get_transmittance_to_sun(atmosphere, transmittance_texture, layer, r_t, mu_s_t);
    }
    vec4 transmittance =
        get_transmittance(atmosphere, transmittance_texture, layer, r, mu, t, ground) * sun;
    vec3 rho = get_densities(atmosphere, r_t - atmosphere.bottom_radius);
    float weight = (i == 0 || i == samples) ? 0.5f : 1.0f;
    rayleigh_sum += transmittance * (rho.x * weight);
    mie_sum += transmittance * (rho.y * weight);
  }
  rayleigh = rayleigh_sum * dt * band.solar_irradiance * band.rayleigh_scattering *
             rayleigh_phase_function(nu);
  mie = mie_sum * dt * band.solar_irradiance * band.mie_scattering *
        mie_phase_function(atmosphere, nu);
}

// ---------------------------------------------------------------------------
// Single scattering in one march for all bands
// ---------------------------------------------------------------------------
// compute_single_scattering above is the direct form of the integral, one band at
// a time, with T(x_0, x_t) from two table lookups per node. The sky pass instead
// marches each view ray once and evaluates every band at every node, from the
// pieces below (compute_single_scattering_marched puts them together for one band,
// so that the CPU twin and the tests run what sky.frag runs):
//  - the nodes crowd around the ray's lowest point (its perigee, t_p = -r mu
//    clamped to the ray), where every density profile peaks: the ray is split
//    there into a near part [0, t_p] and a far part [t_p, ray_length], each part of
//    length l is cut into segments with boundaries at t_p +- l (k / K)^2, and each
//    segment gets `samples_per_segment` uniform intervals (a uniform march would
//    need ~8x the nodes for the same error on a zenith ray through the 1.2 km
//    aerosol layer: trapezoid error h^2 / (12 H^2) per scale height H);
//  - everything that does not depend on wavelength is computed once per node: the
//    radius, the sun's cosine, the three densities, the sun's table coordinate
//    and visible fraction (or, with shadow_march, the shadow ray's column
//    densities);
//  - the view transmittance T(x_0, x_t) = exp(-sum_i beta_i C_i(t)) comes from the
//    column densities C(t) (m) of the three media accumulated along the march on
//    the same nodes (get_view_march_column; Hillaire 2020 accumulates the optical
//    depth along his march likewise), instead of the difference of two table
//    values: no lookups, wavelength independent, and as accurate for rays that
//    meet the ground as for the others, where the table difference tau(b) -
//    tau(a) loses the small optical depth of a short path to the large ones of
//    the reversed rays;
//  - the in-scattering integral uses Simpson's rule wherever the segments allow
//    it and the sunlight is smooth (accumulate_view_march_node).

// The number of segments of the near part ([0, t_p]) and of the far part ([t_p,
// ray_length]) of a march with `segments` segments in all.
int get_view_march_near_segments(float t_p, float ray_length, int segments) {
  if (t_p <= 0.0f) return 0;
  if (t_p >= ray_length) return segments;
  return max(segments / 2, 1);
}
int get_view_march_far_segments(float t_p, float ray_length, int segments) {
  if (t_p <= 0.0f) return segments;  // also for a ray of length 0
  if (t_p >= ray_length) return 0;
  return max(segments / 2, 1);
}

// (j / (K n))^2, with the square interpolated linearly between the segment
// boundaries k / K: node j of a part of K segments of n intervals each, as a
// fraction of the part's length from the perigee.
float get_view_march_part_fraction(int j, int part_segments, int samples_per_segment) {
  int k = min(j / samples_per_segment, part_segments - 1);
  float f = float(j - k * samples_per_segment) / float(samples_per_segment);
  float fk = float(k);
  return (fk * fk + f * (2.0f * fk + 1.0f)) / float(part_segments * part_segments);
}

// The distance from the ray's start of node i in [0, (near + far) n], in
// increasing order: node 0 at 0, node near * n at t_p, the last at ray_length.
float get_view_march_node_distance(float t_p, float ray_length, int near_segments,
                                   int far_segments, int samples_per_segment, int i) {
  int near_nodes = near_segments * samples_per_segment;
  if (near_segments > 0 && i <= near_nodes) {
    return t_p -
           t_p * get_view_march_part_fraction(near_nodes - i, near_segments, samples_per_segment);
  }
  int j = min(i - near_nodes, far_segments * samples_per_segment);
  return t_p + (ray_length - t_p) *
                   get_view_march_part_fraction(j, far_segments, samples_per_segment);
}

// The column densities (m) from the camera to node i, from those to node i - 1
// (`column`), the interval's length h = t_i - t_{i-1} and the densities at nodes
// i - 2 .. i + 1 (repeated at the ends). With Simpson's rule (an even number of
// intervals per segment) each interval integrates the parabola through its pair
// of intervals: h / 12 (5 f_0 + 8 f_1 - f_2) for the first, h / 12 (-f_0 + 8 f_1 +
// 5 f_2) for the second, which add up to Simpson's h / 3 (f_0 + 4 f_1 + f_2); the
// view transmittance then converges as fast as the in-scattering. Otherwise the
// trapezoid rule. Clamped at 0 (a parabola through a density rising from 0 can
// dip below it).
vec3 get_view_march_column(vec3 column, int i, int samples_per_segment, float h,
                           vec3 rho_prev2, vec3 rho_prev, vec3 rho, vec3 rho_next) {
  vec3 increment;
  if (samples_per_segment % 2 != 0) {
    increment = (rho_prev + rho) * (0.5f * h);
  } else if (i % 2 == 1) {
    increment = (5.0f * rho_prev + 8.0f * rho - rho_next) * (h / 12.0f);
  } else {
    increment = (8.0f * rho_prev + 5.0f * rho - rho_prev2) * (h / 12.0f);
  }
  return max(column + increment, vec3(0.0f));
}

// The wavelength-independent part of the sunlight reaching the point at (r_t,
// mu_s_t): with the table, the table coordinate `sun_uv` and the visible part of
// the sun's disk `sun_fraction`; with shadow_march, the column densities
// `sun_column` (m) along the shadow ray to the top with `shadow_samples` intervals
// and a fraction of 0 where the shadow ray meets the planet, 1 elsewhere.
void get_sun_visibility(IN(AtmosphereParameters) atmosphere, float r_t, float mu_s_t,
                        bool shadow_march, int shadow_samples, OUT(vec2) sun_uv,
                        OUT(float) sun_fraction, OUT(vec3) sun_column) {
  sun_uv = vec2(0.0f);
  sun_column = vec3(0.0f);
  if (shadow_march) {
    sun_fraction = ray_intersects_ground(atmosphere, r_t, mu_s_t) ? 0.0f : 1.0f;
    if (sun_fraction > 0.0f) {
      sun_column = compute_column_density_to_top_atmosphere_boundary(atmosphere, r_t, mu_s_t,
                                                                     shadow_samples);
    }
  } else {
    sun_fraction = get_sun_visible_fraction(atmosphere, r_t, mu_s_t);
    if (sun_fraction > 0.0f) sun_uv = get_transmittance_texture_uv_from_r_mu(atmosphere, r_t, mu_s_t);
  }
}

// One band's optical depth along the shadow ray from get_sun_visibility's
// outputs (the table's, or the marched one), and the sun's transmittance (the
// same value as get_transmittance_to_sun, or the marched one).
vec4 get_sun_optical_depth_of_band(IN(AtmosphereBand) band,
                                   IN(sampler2DArray) transmittance_texture, int layer,
                                   bool shadow_march, vec2 sun_uv, vec3 sun_column) {
  if (shadow_march) return get_extinction(band, sun_column);
  return texture(transmittance_texture, vec3(sun_uv, float(layer)));
}
vec4 get_sun_transmittance_of_band(IN(AtmosphereBand) band,
                                   IN(sampler2DArray) transmittance_texture, int layer,
                                   bool shadow_march, vec2 sun_uv, float sun_fraction,
                                   vec3 sun_column) {
  if (sun_fraction <= 0.0f) return vec4(0.0f);
  return exp(-get_sun_optical_depth_of_band(band, transmittance_texture, layer, shadow_march,
                                            sun_uv, sun_column)) *
         sun_fraction;
}

// The in-scattered radiance per unit length (W m^-2 sr^-1 nm^-1 m^-1) at a node
// of one band: the transmittance exp(-(beta . C + tau_sun)) along the view ray
// (the column densities `view_column` accumulated from the camera) and the
// shadow ray (`sun_optical_depth`), one exponential for both, times the visible
// part of the sun's disk and its irradiance, times the scattering coefficients
// at the densities rho and their phase functions (rayleigh_phase, mie_phase,
// sr^-1, for the ray's nu).
vec4 get_single_scattering_integrand(IN(AtmosphereBand) band, vec3 view_column, vec3 rho,
                                     vec4 sun_optical_depth, float sun_fraction,
                                     float rayleigh_phase, float mie_phase) {
  vec4 scattering = band.rayleigh_scattering * (rho.x * rayleigh_phase * sun_fraction) +
                    band.mie_scattering * (rho.y * mie_phase * sun_fraction);
  return exp(-(get_extinction(band, view_column) + sun_optical_depth)) * band.solar_irradiance *
         scattering;
}

// Whether the sunlight at (r, mu_s) is smooth enough along a view ray for
// Simpson's rule: the sun's centre at least 11 disk radii above the horizon (its
// disk 10 radii, 2.7 degrees for the Sun, clear of it). Nearer the horizon the
// shadow ray grazes the ground, its transmittance changes by large factors from
// one node to the next, and the sunlight ends at the planet's shadow within a
// sun diameter; Simpson's alternating weights 4/3, 2/3 would then err more than
// the trapezoid rule. Measured over the view suite of
// tests/test_gpu_vs_reference.cpp at sun -4 and 2 degrees: worst p99 luminance
// error 1.53% with Simpson wherever the disk is whole, 1.34% with this margin
// (4 to 20 radii give the same), 1.34% with the trapezoid rule everywhere.
bool is_sunlight_smooth(IN(AtmosphereParameters) atmosphere, float r, float mu_s) {
  float sin_h = atmosphere.bottom_radius / r;
  float cos_h = -get_horizon_distance(atmosphere, r) / r;
  return mu_s - cos_h >= 11.0f * sin_h * atmosphere.sun_angular_radius;
}

// Adds node i's integrand g to the march's quadrature `sum`. The base rule is the
// trapezoid rule, weight (h_left + h_right) / 2 with h_left = t_i - t_{i-1} and
// h_right = t_{i+1} - t_i (0 at the ray's ends). With an even number of intervals
// per segment (`simpson`), every pair of intervals (nodes 2k, 2k + 1, 2k + 2, of
// equal spacing h: the segments start at even nodes) whose three nodes all have
// smooth sunlight (`lit`, is_sunlight_smooth) gets Simpson's rule instead: error h^4 / (180 H^4)
// per scale height H where the trapezoid errs by h^2 / (12 H^2), e.g. 0.05%
// instead of 1.7% of the aerosols' in-scattering on a zenith ray from the ground
// with 8 x 4 intervals. Simpson minus trapezoid is h / 6 (-g_0 + 2 g_1 - g_2); it
// collects in `pending` over the pair and joins the sum at the pair's last node
// if the pair was lit throughout (`pair_lit`, the AND of `lit` over the pair's
// first two nodes, kept by the caller). Other pairs keep the trapezoid rule.
void accumulate_view_march_node(vec4 g, int i, bool simpson, float h_left, float h_right,
                                bool lit, bool pair_lit, INOUT(vec4) sum, INOUT(vec4) pending) {
  sum += g * (0.5f * (h_left + h_right));
  if (!simpson) return;
  if (i % 2 == 1) {
    pending += g * (h_left / 3.0f);
  } else {
    pending += g * (-h_left / 6.0f);
    if (i > 0 && pair_lit && lit) sum += pending;
    pending = g * (-h_right / 6.0f);
  }
}

// The whole march for one band (sky.frag runs the same steps for all bands at
// once): the single-scattered radiance (Rayleigh plus Mie, W m^-2 sr^-1 nm^-1)
// along the ray from (r, mu) over [0, ray_length] with `segments` segments of
// `samples_per_segment` intervals, as compute_single_scattering defines it; also
// the transmittance along the whole ray, exp(-beta . C(ray_length)).
void compute_single_scattering_marched(IN(AtmosphereParameters) atmosphere,
                                       IN(AtmosphereBand) band,
                                       IN(sampler2DArray) transmittance_texture, int layer,
                                       float r, float mu, float mu_s, float nu,
                                       float ray_length, int segments, int samples_per_segment,
                                       bool shadow_march, int shadow_samples,
                                       OUT(vec4) radiance, OUT(vec4) transmittance) {
  float march_length = max(ray_length, 0.0f);
  float t_p = clamp(-r * mu, 0.0f, march_length);
  int near_segments = get_view_march_near_segments(t_p, march_length, segments);
  int far_segments = get_view_march_far_segments(t_p, march_length, segments);
  int intervals = (near_segments + far_segments) * samples_per_segment;
  bool simpson = samples_per_segment % 2 == 0;
  float rayleigh_phase = rayleigh_phase_function(nu);
  float mie_phase = mie_phase_function(atmosphere, nu);
  vec4 sum = vec4(0.0f);
  vec4 pending = vec4(0.0f);
  bool pair_lit = false;
  vec3 column = vec3(0.0f);
  // The densities are computed one node ahead, for the column step.
  float t_prev = 0.0f;
  float t = 0.0f;
  float r_t = clamp_radius(atmosphere, r);
  vec3 rho = get_densities(atmosphere, r_t - atmosphere.bottom_radius);
  vec3 rho_prev = rho;
  vec3 rho_prev2 = rho;
  for (int i = 0; i <= intervals; ++i) {
    float t_next = i < intervals ? get_view_march_node_distance(t_p, march_length, near_segments,
                                                                far_segments, samples_per_segment,
                                                                i + 1)
                                 : t;
    float r_next = clamp_radius(atmosphere, radius_at_distance(r, mu, t_next));
    vec3 rho_next = get_densities(atmosphere, r_next - atmosphere.bottom_radius);
    column = get_view_march_column(column, i, samples_per_segment, t - t_prev, rho_prev2,
                                   rho_prev, rho, rho_next);
    float mu_s_t = cosine_at_distance(r, mu_s, nu, t, r_t);
    vec2 sun_uv;
    float sun_fraction;
    vec3 sun_column;
    get_sun_visibility(atmosphere, r_t, mu_s_t, shadow_march, shadow_samples, sun_uv,
                       sun_fraction, sun_column);
    bool lit = is_sunlight_smooth(atmosphere, r_t, mu_s_t);
    vec4 g = vec4(0.0f);
    if (sun_fraction > 0.0f) {
      vec4 sun_optical_depth = get_sun_optical_depth_of_band(
          band, transmittance_texture, layer, shadow_march, sun_uv, sun_column);
      g = get_single_scattering_integrand(band, column, rho, sun_optical_depth, sun_fraction,
                                          rayleigh_phase, mie_phase);
    }
    accumulate_view_march_node(g, i, simpson, t - t_prev, t_next - t, lit, pair_lit, sum,
                               pending);
    pair_lit = i % 2 == 0 ? lit : pair_lit && lit;
    rho_prev2 = rho_prev;
    rho_prev = rho;
    rho = rho_next;
    r_t = r_next;
    t_prev = t;
    t = t_next;
  }
  radiance = sum;
  transmittance = exp(-get_extinction(band, column));
}

// The ground's and the sun disk's radiance from transmittances already known (the
// march's view transmittance, one sun lookup): compute_ground_radiance and
// compute_sun_disk_radiance below, less their lookups. `sun` is the sunlight's
// transmittance at the ground point, where the sun's zenith cosine is mu_s_ground.
vec4 get_ground_radiance(IN(AtmosphereBand) band, vec4 sun, float mu_s_ground,
                         vec4 view_transmittance) {
  return band.ground_albedo * (1.0f / kPi) * band.solar_irradiance * sun *
         max(mu_s_ground, 0.0f) * view_transmittance;
}
// The solid angle of the sun's disk, 2 pi (1 - cos alpha) sr, written as
// 4 pi sin^2(alpha / 2): in float, 1 - cos(0.0047) keeps only ~0.5% of its digits.
// The disk's mean radiance is the solar irradiance over this solid angle, as in
// the reference integrator.
float sun_disk_solid_angle(float alpha) {
  float s = sin(0.5f * alpha);
  return 4.0f * kPi * s * s;
}
vec4 get_sun_disk_radiance(IN(AtmosphereParameters) atmosphere, IN(AtmosphereBand) band,
                           vec4 view_transmittance) {
  return band.solar_irradiance / sun_disk_solid_angle(atmosphere.sun_angular_radius) *
         view_transmittance;
}

// ---------------------------------------------------------------------------
// Ground and sun
// ---------------------------------------------------------------------------

// Radiance reaching the camera at (r, mu) from the ground where its ray meets it
// (zero if it does not): a Lambertian surface of albedo a lit by the transmitted
// sun, a / pi * E_sun * T_sun * max(mu_s_ground, 0), attenuated by the
// transmittance from the ground back to the camera. Single scattering only: no
// skylight on the ground.
vec4 compute_ground_radiance(IN(AtmosphereParameters) atmosphere, IN(AtmosphereBand) band,
                             IN(sampler2DArray) transmittance_texture, int layer, float r,
                             float mu, float mu_s, float nu) {
  if (!ray_intersects_ground(atmosphere, r, mu)) return vec4(0.0f);
  float d = distance_to_bottom_atmosphere_boundary(atmosphere, r, mu);
  float r_g = atmosphere.bottom_radius;
  float mu_s_g = cosine_at_distance(r, mu_s, nu, d, r_g);
  vec4 sun = get_transmittance_to_sun(atmosphere, transmittance_texture, layer, r_g, mu_s_g);
  vec4 view = get_transmittance(atmosphere, transmittance_texture, layer, r, mu, d, true);
  return get_ground_radiance(band, sun, mu_s_g, view);
}

// Radiance of the sun's disk seen from (r, mu) when the view direction is within
// the sun's angular radius alpha of it (nu >= cos alpha) and the ray does not meet
// the ground: the disk's mean radiance E_sun / sun_disk_solid_angle(alpha), times
// the transmittance along the view ray to the top. Zero elsewhere.
vec4 compute_sun_disk_radiance(IN(AtmosphereParameters) atmosphere, IN(AtmosphereBand) band,
                               IN(sampler2DArray) transmittance_texture, int layer, float r,
                               float mu, float nu) {
  if (nu < cos(atmosphere.sun_angular_radius) || ray_intersects_ground(atmosphere, r, mu)) {
    return vec4(0.0f);
  }
  return get_sun_disk_radiance(atmosphere, band,
                               get_transmittance_to_top_atmosphere_boundary(
                                   atmosphere, transmittance_texture, layer, r, mu));
}
