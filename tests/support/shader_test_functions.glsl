// shader_test_functions.glsl -- shared-source functions that only the tests use
// (GLSL and C++, like shaders/shared/; tests/support/shader_test_functions.h
// compiles it as C++, the GPU tests as GLSL): direct forms of integrals that
// the passes compute otherwise, to check those against, and a one-band driver
// of the view march.
#ifndef ATMOSPHERE_SHADER_TEST_FUNCTIONS_GLSL
#define ATMOSPHERE_SHADER_TEST_FUNCTIONS_GLSL

#include "march.glsl"
#include "transmittance.glsl"
#include "view_ray.glsl"

// The optical depth and transmittance to the top by quadrature (what a table
// texel holds, per band).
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

// The passes' march (march_view_ray, single scattering: the view's
// multiple_scattering must be 0, so the table stands in for the unread
// multiple-scattering table) with the view's quadrature along the
// ray from (r, altitude h, mu) over [0, ray_length], as radiance and the
// transmittance of band 0. With the lane-selecting colours of
// tests/support/shader_test_functions.h's lane_uniforms (one band, each lane
// into a channel of its own), the radiance is band 0's, lane by lane (lanes 0
// to 2; lane 3 is 0, as in the RGB mode's band). On the GPU, ATMOSPHERE_BANDS
// must be 1.
void compute_single_scattering_marched(ATMOSPHERE_UNIFORMS_PARAMS
                                           IN(sampler2DArray) transmittance_texture,
                                       float r, float h, float mu, float mu_s, float nu,
                                       float ray_length, OUT(vec4) radiance,
                                       OUT(vec4) transmittance) {
  ViewRay ray;
  ray.r = r;
  ray.h = h;
  ray.mu = mu;
  ray.mu_s = mu_s;
  ray.nu = nu;
  ray.offset = 0.0f;
  ray.in_atmosphere = true;
  ViewMarchColumns columns;
  vec3 l = march_view_ray(ATMOSPHERE_UNIFORMS_ARGS transmittance_texture, transmittance_texture, ray,
                          ray_length, columns);
  radiance = vec4(l.x, l.y, l.z, 0.0f);
  transmittance = get_view_march_transmittance(u_atmosphere.bands[0], columns);
}

// The view ray of the planet-relative (r, mu, mu_s, nu): the camera on the +z
// axis at radius r, the view direction in the x-z plane, the sun at zenith
// cosine mu_s and cosine nu to the view.
void get_test_view_ray(IN(AtmosphereParameters) atmosphere, float r, float mu, float mu_s,
                       float nu, OUT(ViewRay) ray) {
  float sin_v = safe_sqrt(1.0f - mu * mu);
  vec3 direction = vec3(sin_v, 0.0f, mu);
  float sun_x = sin_v > 1e-6f ? (nu - mu * mu_s) / sin_v : safe_sqrt(1.0f - mu_s * mu_s);
  sun_x = clamp(sun_x, -1.0f, 1.0f);
  vec3 sun = vec3(sun_x, safe_sqrt(1.0f - mu_s * mu_s - sun_x * sun_x), mu_s);
  get_view_ray(atmosphere, vec4(0.0f, 0.0f, r, r - atmosphere.bottom_radius), sun, direction, ray);
}

// The functions that tests/test_gpu_shader_functions.cpp runs on the GPU and on
// the CPU, by number, on one input texel: in0 = (r, mu, mu_s, nu), in1.x = a
// distance d (m). Band 0 (layer 0) of `u`, with its fog.
vec4 evaluate_test_function(ATMOSPHERE_UNIFORMS_PARAMS int f, IN(sampler2DArray) table, vec4 in0,
                            vec4 in1) {
  float r = in0.x;
  float mu = in0.y;
  float mu_s = in0.z;
  float nu = in0.w;
  float d = in1.x;
  bool ground = ray_intersects_ground(u_atmosphere.atmosphere, r, mu);
  float boundary = distance_to_nearest_atmosphere_boundary(u_atmosphere.atmosphere, r, mu, ground);
  float h = r - u_atmosphere.atmosphere.bottom_radius;
  if (f == 0) {
    return vec4(distance_to_top_atmosphere_boundary(u_atmosphere.atmosphere, r, mu),
                ground ? distance_to_bottom_atmosphere_boundary(u_atmosphere.atmosphere, r, mu) : 0.0f,
                ground ? 1.0f : 0.0f, radius_at_distance(r, mu, d));
  }
  if (f == 1) {
    float r_d = clamp_radius(u_atmosphere.atmosphere, radius_at_distance(r, mu, d));
    return vec4(get_transmittance_texture_uv_from_r_mu(
                    u_atmosphere.atmosphere, r, max(mu, -get_horizon_distance(u_atmosphere.atmosphere, r) / r)),
                get_sun_visible_fraction(u_atmosphere.atmosphere, r, mu_s),
                cosine_at_distance(r, mu_s, nu, d, r_d));
  }
  if (f == 2) {
    return vec4(rayleigh_phase_function(nu),
                henyey_greenstein_phase_function(u_atmosphere.atmosphere.mie_g, nu),
                cornette_shanks_phase_function(u_atmosphere.atmosphere.mie_g, nu),
                mie_phase_function(u_atmosphere.atmosphere, nu));
  }
  if (f == 3) {
    vec3 rho = get_densities(u_atmosphere.atmosphere, h);
    return vec4(rho.x, rho.y, rho.z, clamp_radius(u_atmosphere.atmosphere, r));
  }
  if (f == 4) {
    return compute_optical_depth_to_top_atmosphere_boundary(u_atmosphere.atmosphere, u_atmosphere.bands[0], r, abs(mu),
                                                            40);
  }
  if (f == 5) return get_transmittance_to_top_atmosphere_boundary(u_atmosphere.atmosphere, table, 0, r, mu);
  if (f == 6) return get_transmittance(u_atmosphere.atmosphere, table, 0, r, mu, d, ground);
  if (f == 7 || f == 8 || f == 9) {
    vec4 rayleigh;
    vec4 mie;
    compute_single_scattering(u_atmosphere.atmosphere, u_atmosphere.bands[0], table, 0, r, mu, mu_s, nu, boundary, 16,
                              f == 9, 16, rayleigh, mie);
    return f == 8 ? mie : rayleigh;
  }
  if (f == 10) return compute_ground_radiance(u_atmosphere.atmosphere, u_atmosphere.bands[0], table, 0, r, mu, mu_s, nu);
  if (f == 11) return compute_sun_disk_radiance(u_atmosphere.atmosphere, u_atmosphere.bands[0], table, 0, r, mu, nu);
  if (f == 12) return get_transmittance_to_sun(u_atmosphere.atmosphere, table, 0, r, mu_s);
  if (f == 13) {
    float r2 = r;
    float mu2 = mu;
    float offset;
    bool inside = move_to_top_atmosphere_boundary(u_atmosphere.atmosphere, r2, mu2, offset);
    return vec4(r2, mu2, offset, inside ? 1.0f : 0.0f);
  }
  if (f >= 14 && f <= 16) {
    // 16: the harness sets u_view.shadow_march.
    vec4 radiance;
    vec4 transmittance;
    compute_single_scattering_marched(ATMOSPHERE_UNIFORMS_ARGS table,
                                      clamp_radius(u_atmosphere.atmosphere, r), max(h, 0.0f), mu,
                                      mu_s, nu, boundary, radiance, transmittance);
    return f == 15 ? transmittance : radiance;
  }
  if (f == 17) {
    // The march's pieces (split at the perigee and the planet's shadow) for 8
    // segments of 3 intervals.
    float t_p = clamp(-r * mu, 0.0f, boundary);
    vec2 shadow = get_view_march_shadow(u_atmosphere.atmosphere, r, h, mu, mu_s, nu, boundary);
    vec4 ends;
    ivec4 last;
    get_view_march_pieces(t_p, shadow, boundary, 8, 3, ends, last);
    return vec4(get_view_march_node_distance(t_p, shadow, ends, last, 3, 1),
                get_view_march_node_distance(t_p, shadow, ends, last, 3, 7),
                get_view_march_node_distance(t_p, shadow, ends, last, 3, 13),
                get_view_march_node_distance(t_p, shadow, ends, last, 3, last.w));
  }
  if (f == 23) {
    // The march's shadow interval and perigee on the ray to the boundary.
    float t_p = clamp(-r * mu, 0.0f, boundary);
    vec2 shadow = get_view_march_shadow(u_atmosphere.atmosphere, r, h, mu, mu_s, nu, boundary);
    return vec4(shadow, t_p, boundary);
  }
  if (f == 18) {
    // The GL fog factor at distance d, the fog's column over [0, min(d, boundary)]
    // and toward the sun, erfcx at d / 1 km.
    float r0 = clamp_radius(u_atmosphere.atmosphere, r);
    float h0 = max(h, 0.0f);
    return vec4(get_gl_fog_factor(u_atmosphere.fog, d), get_fog_column(u_atmosphere.fog.profile, r0, h0, mu, min(d, boundary)),
                ray_intersects_ground(u_atmosphere.atmosphere, r0, mu_s)
                    ? 0.0f
                    : get_fog_column(u_atmosphere.fog.profile, r0, h0, mu_s,
                                     distance_to_top_atmosphere_boundary(u_atmosphere.atmosphere, r0, mu_s)),
                erfcx_nonnegative(d * 1e-3f));
  }
  if (f == 19) {
    vec4 x = vec4(d * 1e-5f, d * 1e-4f, d * 1e-3f, mu_s + 1.0f);
    return get_fitted_weight_of_start(x) + 2.0f * get_fitted_weight_of_end(x);
  }
  ViewRay ray;
  get_test_view_ray(u_atmosphere.atmosphere, r, mu, mu_s, nu, ray);
  if (f == 20) return vec4(get_sky_radiance(ATMOSPHERE_UNIFORMS_ARGS table, table, ray), 0.0f);
  vec3 inscatter;
  vec3 transmittance;
  get_aerial_perspective(ATMOSPHERE_UNIFORMS_ARGS table, table, ray, d, 1.0f, inscatter, transmittance);
  return f == 21 ? vec4(inscatter, 0.0f) : vec4(transmittance, 0.0f);
}

#endif  // ATMOSPHERE_SHADER_TEST_FUNCTIONS_GLSL
