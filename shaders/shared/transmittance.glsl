// transmittance.glsl -- the transmittance table: its (r, mu) <-> (u, v)
// mapping, the column-density quadrature it is built from, and its lookups.
// Rules of the shared source: see geometry.glsl.
#ifndef ATMOSPHERE_TRANSMITTANCE_GLSL
#define ATMOSPHERE_TRANSMITTANCE_GLSL

#include "geometry.glsl"
#include "media.glsl"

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

// The column densities (m) of the table's texel whose centre is `texel_centre`
// texels from the table's corner ((i + 0.5, j + 0.5) for texel i of a row, row
// j: gl_FragCoord.xy in a fragment shader, the invocation's texel + 0.5 in a
// compute shader), with `samples` intervals per part of its ray. Every build
// of the table (the GPU's passes, the CPU's reference build) calls this, so
// that a texel means the same (r, mu) in all of them; a band's optical depth is
// then get_extinction(band, column).
vec3 compute_transmittance_table_texel_column(IN(AtmosphereParameters) atmosphere,
                                              vec2 texel_centre, int samples) {
  vec2 uv = texel_centre / vec2(float(atmosphere.transmittance_width),
                                float(atmosphere.transmittance_height));
  float r;
  float mu;
  get_r_mu_from_transmittance_texture_uv(atmosphere, uv, r, mu);
  return compute_column_density_to_top_atmosphere_boundary(atmosphere, r, mu, samples);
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

#endif  // ATMOSPHERE_TRANSMITTANCE_GLSL
