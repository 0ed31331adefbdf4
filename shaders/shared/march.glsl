// march.glsl -- the view march: single scattering (and fog) along a view ray,
// for every band, shared by every pass and by the CPU.
// Rules of the shared source: see geometry.glsl.
#ifndef ATMOSPHERE_MARCH_GLSL
#define ATMOSPHERE_MARCH_GLSL

#include "colour.glsl"
#include "fog.glsl"
#include "geometry.glsl"
#include "media.glsl"
#include "transmittance.glsl"
#ifndef ATMOSPHERE_CPP
#include "uniforms.glsl"
#endif

// ---------------------------------------------------------------------------
// Single scattering along a view ray, in one march for all bands
// ---------------------------------------------------------------------------
// Along the view ray from (r, mu) over [0, length], sunlight (sun zenith cosine
// mu_s at the start, cosine nu between the view and the sun directions) is
// scattered toward the camera at every point x_t:
//   L = integral_0^length T(x_0, x_t) [E_sun T_sun(x_t) (beta_R rho_R p_R(nu) +
//       beta_M rho_M p_M(nu) + beta_F rho_F p_F(nu)) + beta_F rho_F L_ambient] dt
// with the fog medium (F, fog.h) as a fourth medium when there is one, and T the
// transmittance of all of them. The sky pass and the composite march each view
// ray once, in march_view_ray, which evaluates every band at every node; the CPU
// and the tests run the same function.
// How:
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
//    it, the sunlight is smooth and the fog thin (accumulate_view_march), and
//    otherwise a trapezoid rule fitted to the fog's exponential attenuation
//    (get_view_march_band_radiance): fog of any density on any node spacing.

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
// outputs (the table's, or the marched one).
vec4 get_sun_optical_depth_of_band(IN(AtmosphereBand) band,
                                   IN(sampler2DArray) transmittance_texture, int layer,
                                   bool shadow_march, vec2 sun_uv, vec3 sun_column) {
  if (shadow_march) return get_extinction(band, sun_column);
  return texture(transmittance_texture, vec3(sun_uv, float(layer)));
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

// Segments of a view march (view_samples is the number of intervals, split
// evenly between them).
const int kViewSegments = 8;

// Simpson's correction is applied to a pair of intervals only if the fog's
// optical depth across it (at its largest extinction) is below this: the fog's
// transmittance then changes by at most 1% over the pair, nearly linearly, and
// Simpson's rule on the fogged integrand stays fourth order; thicker fog keeps
// the fitted trapezoid rule, exact for the fog's exponential.
const float kSimpsonMaxFogOpticalDepth = 0.01f;

// The fitted trapezoid rule. On an interval of length h whose fog optical depth
// grows linearly by x (from T_0 = exp(-tau_0) at its start), with the rest of
// the integrand f linear between its end values f_0, f_1:
//   integral = h T_0 (f_0 A(x) + f_1 B(x)),
//   A(x) = integral_0^1 (1 - s) e^(-x s) ds,  B(x) = integral_0^1 s e^(-x s) ds.
// A(0) = B(0) = 1/2 is the trapezoid rule; for large x the weights fall as 1/x,
// as the fog hides the far end. The fog's own in-scattering, albedo q dtau_F
// with tau_F its optical depth (which jumps where the fog starts and stops
// where it is cut off), is integrated over tau_F instead: with the source q
// linear in tau_F, integral = albedo T_0 x (q_0 A(x) + q_1 B(x)).
// A(x) = sum_n (-x)^n / (n + 2)!, B(x) = sum_n (-x)^n / (n! (n + 2)); below x =
// 1/2 the series to n = 7 (truncation < 2e-8), above it the closed forms
// B = (1 - (1 + x) e^-x) / x^2, A = (1 - e^-x) / x - B (cancellation < 2e-6).
vec4 get_fitted_weight_of_start(vec4 x) {
  vec4 series =
      0.5f -
      x * (1.0f / 6.0f -
           x * (1.0f / 24.0f -
                x * (1.0f / 120.0f -
                     x * (1.0f / 720.0f -
                          x * (1.0f / 5040.0f - x * (1.0f / 40320.0f - x * (1.0f / 362880.0f)))))));
  vec4 y = max(x, vec4(0.5f));
  vec4 e = exp(-y);
  vec4 closed = (1.0f - e) / y - (1.0f - (1.0f + y) * e) / (y * y);
  return mix(closed, series, lessThan(x, vec4(0.5f)));
}
vec4 get_fitted_weight_of_end(vec4 x) {
  vec4 series =
      0.5f -
      x * (1.0f / 3.0f -
           x * (1.0f / 8.0f -
                x * (1.0f / 30.0f -
                     x * (1.0f / 144.0f -
                          x * (1.0f / 840.0f - x * (1.0f / 5760.0f - x * (1.0f / 45360.0f)))))));
  vec4 y = max(x, vec4(0.5f));
  vec4 closed = (1.0f - (1.0f + y) * exp(-y)) / (y * y);
  return mix(closed, series, lessThan(x, vec4(0.5f)));
}

// The number of bands the march loops over: a compile-time constant on the GPU
// (the passes are built per band count), so that the band loop unrolls; llvmpipe
// runs a loop with a bound read from a uniform buffer 1.8x slower (measured,
// bench_sky_pass, RGB). On the CPU, the atmosphere's band_count.
#ifdef ATMOSPHERE_CPP
#define ATMOSPHERE_BAND_COUNT (u_atmosphere.atmosphere.band_count)
#else
#define ATMOSPHERE_BAND_COUNT ATMOSPHERE_BANDS
#endif

// Whether the fog medium is on: on the GPU a compile-time constant the pass
// defines (true or false; the passes are built per fog kind), because llvmpipe
// runs both sides of every branch, uniform or not, and the fog's closed forms
// and fitted weights at every node cost it 3x the whole sky pass when they were
// skipped by a run-time test (measured, bench_sky_pass, RGB, single-threaded CPU
// time: 3120 ms against 1040 ms). On the CPU, the fog's mode.
#ifdef ATMOSPHERE_CPP
#define ATMOSPHERE_FOG_MEDIUM (u_atmosphere.fog.mode == kFogMedium)
#endif

// A view ray from the camera, planet-relative: where its march starts (radius r,
// altitude h (exact, see altitude_at_distance), cosines mu, mu_s, nu there;
// `offset` m from the camera, when the camera is above the atmosphere) and
// whether it meets the atmosphere at all.
struct ViewRay {
  float r;
  float h;
  float mu;
  float mu_s;
  float nu;
  float offset;
  bool in_atmosphere;
};

// What a march leaves for the ray's end: the column densities (m) of the
// atmosphere's media and of the fog, from the start to the end.
struct ViewMarchColumns {
  vec3 atmosphere;
  float fog;
};

// The fog's view-ray column (m) from the march's start to distance t: zero
// before the fog's start (at fog_start, where the ray is at radius fog_r,
// altitude fog_h, cosine fog_mu), clamped at its cutoff column.
float get_view_march_fog_column(IN(FogParameters) fog, float fog_start, float fog_r, float fog_h,
                                float fog_mu, float t) {
  if (t <= fog_start) return 0.0f;
  return min(get_fog_column(fog.profile, fog_r, fog_h, fog_mu, t - fog_start), fog.cutoff_column);
}

// Node i's contribution for one band, from the wavelength-independent node
// data: `weighted`, its quadrature weight times its integrand (W m^-2 sr^-1
// nm^-1), and `integrand`, the atmosphere's in-scattering per unit length there
// (with the fog's transmittance), for Simpson's correction. rho and column: the
// atmosphere's densities and its column densities from the start; the sun's
// table coordinate or marched column, visible fraction and fog column (see
// get_sun_visibility); the phase functions (Rayleigh, Mie, fog) at nu; the
// lengths of the intervals left and right of the node; the fog's view columns
// at nodes i - 1, i, i + 1 (with_fog: the fog medium is on). The view
// transmittance exp(-beta . C) comes from the columns accumulated along the march
// (no lookups; Hillaire 2020 does likewise), the sunlight's from the table (or
// the shadow march) times the fog's along the sun ray; without fog one
// exponential serves both.
void get_view_march_band_radiance(IN(AtmosphereBand) band,
                                  IN(sampler2DArray) transmittance_texture, int layer,
                                  bool shadow_march, vec3 rho, vec3 column, vec2 sun_uv,
                                  float sun_fraction, vec3 sun_column, float fog_sun_column,
                                  vec3 phases, float h_left, float h_right, bool with_fog,
                                  vec3 fog_columns, OUT(vec4) weighted, OUT(vec4) integrand) {
  vec4 scattering = band.rayleigh_scattering * (rho.x * phases.x) +
                    band.mie_scattering * (rho.y * phases.y);
  vec4 tau_view = get_extinction(band, column);
  vec4 tau_sun = vec4(0.0f);
  if (sun_fraction > 0.0f) {
    tau_sun = get_sun_optical_depth_of_band(band, transmittance_texture, layer, shadow_march,
                                            sun_uv, sun_column) +
              band.fog_extinction * fog_sun_column;
  }
  if (!with_fog) {
    integrand = exp(-(tau_view + tau_sun)) * (band.solar_irradiance * sun_fraction) * scattering;
    weighted = integrand * (0.5f * (h_left + h_right));
    return;
  }
  vec4 view = exp(-tau_view);
  vec4 sun =
      sun_fraction > 0.0f ? exp(-tau_sun) * (band.solar_irradiance * sun_fraction) : vec4(0.0f);
  vec4 f = view * sun * scattering;
  vec4 q = view * (sun * phases.z + band.fog_ambient_radiance);
  float c_left = fog_columns.y - fog_columns.x;
  float c_right = fog_columns.z - fog_columns.y;
  vec4 fog_here = exp(-band.fog_extinction * fog_columns.y);
  vec4 left = exp(-band.fog_extinction * fog_columns.x) *
              get_fitted_weight_of_end(band.fog_extinction * c_left);
  vec4 right = fog_here * get_fitted_weight_of_start(band.fog_extinction * c_right);
  weighted = f * (h_left * left + h_right * right) +
             q * band.fog_scattering * (c_left * left + c_right * right);
  integrand = f * fog_here;
}

// The march along `ray` over [0, segment_length] for every band of the
// atmosphere, with the view's quadrature: returns the in-scattered radiance summed into linear
// sRGB (cd m^-2) through the bands' colour weights, and leaves the columns to
// the end in `columns` (for get_view_march_transmittance). The quadrature is
// linear and its rule (Simpson or not per pair of intervals) is the same for
// every band, so the bands are summed into linear sRGB at each node, into one
// sum: no per-band accumulators.
//
// The rule per node. The base rule (`weighted`) is the trapezoid rule, fitted to
// the fog. With an even number of intervals per segment, every pair of
// intervals (nodes 2k, 2k + 1, 2k + 2, of equal spacing h: the segments start at
// even nodes) whose three nodes all have smooth sunlight and across which the
// fog is thin gets Simpson's rule instead: error h^4 / (180 H^4) per scale
// height H where the trapezoid errs by h^2 / (12 H^2), e.g. 0.05% instead of
// 1.7% of the aerosols' in-scattering on a zenith ray from the ground with 8 x 4
// intervals. Simpson minus trapezoid is h / 6 (-g_0 + 2 g_1 - g_2); it collects
// in `pending` over the pair and joins the sum at the pair's last node if the
// pair qualified. Other pairs keep the base rule.
//
// Written as one function with its state in local variables, not as a state
// struct passed to step functions: Mesa copies struct arguments, and llvmpipe
// ran the struct-and-steps form of this loop 1.7x slower (measured,
// bench_sky_pass, RGB, single-threaded CPU time). Every caller (both passes, the
// CPU and the tests) runs this function.
vec3 march_view_ray(ATMOSPHERE_UNIFORMS_PARAMS IN(sampler2DArray) transmittance_texture,
                    IN(ViewRay) ray, float segment_length, OUT(ViewMarchColumns) columns) {
  // Read from the uniform buffer once per ray: llvmpipe reloads a uniform
  // buffer's values at every use.
  AtmosphereParameters atmosphere = u_atmosphere.atmosphere;
  bool shadow_march = u_view.shadow_march != 0;
  float length = max(segment_length, 0.0f);
  int segments = min(kViewSegments, u_view.view_samples);
  int samples_per_segment = max(u_view.view_samples / segments, 1);
  float t_p = clamp(-ray.r * ray.mu, 0.0f, length);
  int near_segments = get_view_march_near_segments(t_p, length, segments);
  int far_segments = get_view_march_far_segments(t_p, length, segments);
  int intervals = (near_segments + far_segments) * samples_per_segment;
  bool simpson = samples_per_segment % 2 == 0;
  bool with_fog = ATMOSPHERE_FOG_MEDIUM;
  vec3 phases = vec3(rayleigh_phase_function(ray.nu), mie_phase_function(atmosphere, ray.nu),
                     henyey_greenstein_phase_function(u_atmosphere.fog.g, ray.nu));
  // Where the fog starts along the march (its start distance is from the
  // camera, the march's start `offset` from it).
  float fog_start = clamp(u_atmosphere.fog.start_distance - ray.offset, 0.0f, length);
  float fog_r = radius_at_distance(ray.r, ray.mu, fog_start);
  float fog_h = max(altitude_at_distance(ray.h, ray.r, ray.mu, fog_start), 0.0f);
  float fog_mu = cosine_at_distance(ray.r, ray.mu, 1.0f, fog_start, fog_r);

  vec4 sum = vec4(0.0f);
  vec4 pending = vec4(0.0f);
  bool pair_lit = false;
  float pair_fog_column = 0.0f;
  vec3 column = vec3(0.0f);
  vec3 fog_columns = vec3(0.0f);  // the fog's view columns at nodes i - 1, i, i + 1
  // The densities are computed one node ahead, for the column step.
  float t_prev = 0.0f;
  float t = 0.0f;
  float r_t = clamp_radius(atmosphere, ray.r);
  float h_t = max(ray.h, 0.0f);
  vec3 rho = get_densities(atmosphere, h_t);
  vec3 rho_prev = rho;
  vec3 rho_prev2 = rho;
  for (int i = 0; i <= intervals; ++i) {
    float t_next = i < intervals ? get_view_march_node_distance(t_p, length, near_segments,
                                                                far_segments, samples_per_segment,
                                                                i + 1)
                                 : t;
    float r_next = clamp_radius(atmosphere, radius_at_distance(ray.r, ray.mu, t_next));
    float h_next = max(altitude_at_distance(ray.h, ray.r, ray.mu, t_next), 0.0f);
    vec3 rho_next = get_densities(atmosphere, h_next);
    column = get_view_march_column(column, i, samples_per_segment, t - t_prev, rho_prev2, rho_prev,
                                   rho, rho_next);
    if (with_fog) {
      fog_columns.z = get_view_march_fog_column(u_atmosphere.fog, fog_start, fog_r, fog_h, fog_mu, t_next);
    }
    // The sunlight at node i.
    float mu_s_t = cosine_at_distance(ray.r, ray.mu_s, ray.nu, t, r_t);
    vec2 sun_uv;
    float sun_fraction;
    vec3 sun_column;
    get_sun_visibility(atmosphere, r_t, mu_s_t, shadow_march, u_view.shadow_samples, sun_uv,
                       sun_fraction, sun_column);
    float fog_sun_column = 0.0f;
    if (with_fog && sun_fraction > 0.0f) {
      fog_sun_column =
          get_fog_column(u_atmosphere.fog.profile, r_t, h_t, mu_s_t,
                         distance_to_top_atmosphere_boundary(atmosphere, r_t, mu_s_t));
    }
    bool lit = is_sunlight_smooth(atmosphere, r_t, mu_s_t);
    float h_left = t - t_prev;
    float h_right = t_next - t;
    vec4 weighted = vec4(0.0f);
    vec4 integrand = vec4(0.0f);
    if (sun_fraction > 0.0f || with_fog) {
      for (int k = 0; k < ATMOSPHERE_BAND_COUNT; ++k) {
        vec4 band_weighted;
        vec4 band_integrand;
        get_view_march_band_radiance(u_atmosphere.bands[k], transmittance_texture, k, shadow_march, rho,
                                     column, sun_uv, sun_fraction, sun_column, fog_sun_column,
                                     phases, h_left, h_right, with_fog, fog_columns,
                                     band_weighted, band_integrand);
        weighted += vec4(get_band_radiance_rgb(u_atmosphere.colours[k], band_weighted), 0.0f);
        integrand += vec4(get_band_radiance_rgb(u_atmosphere.colours[k], band_integrand), 0.0f);
      }
    }
    sum += weighted;
    if (simpson) {
      if (i % 2 == 1) {
        pending += integrand * (h_left / 3.0f);
        pair_lit = pair_lit && lit;
      } else {
        pending += integrand * (-h_left / 6.0f);
        bool fog_thin =
            (fog_columns.y - pair_fog_column) * u_atmosphere.fog.max_extinction <= kSimpsonMaxFogOpticalDepth;
        if (i > 0 && pair_lit && lit && fog_thin) sum += pending;
        pending = integrand * (-h_right / 6.0f);
        pair_lit = lit;
        pair_fog_column = fog_columns.y;
      }
    }
    rho_prev2 = rho_prev;
    rho_prev = rho;
    rho = rho_next;
    r_t = r_next;
    h_t = h_next;
    t_prev = t;
    t = t_next;
    fog_columns = vec3(fog_columns.y, fog_columns.z, fog_columns.z);
  }
  columns.atmosphere = column;
  columns.fog = fog_columns.y;
  return vec3(sum);
}

// After the march: one band's transmittance along the whole ray (atmosphere and
// fog).
vec4 get_view_march_transmittance(IN(AtmosphereBand) band, IN(ViewMarchColumns) columns) {
  return exp(-(get_extinction(band, columns.atmosphere) + band.fog_extinction * columns.fog));
}

// The sunlight's transmittance to the ray's end point on the ground, where the
// sun's zenith cosine is mu_s_ground: the table's, the visible part of the disk
// (ground_uv, ground_fraction from get_sun_visibility) and the fog's (its
// column toward the sun from the ground, fog_sun_column).
vec4 get_ground_sun_transmittance(IN(AtmosphereBand) band,
                                  IN(sampler2DArray) transmittance_texture, int layer,
                                  vec2 ground_uv, float ground_fraction, float fog_sun_column) {
  if (ground_fraction <= 0.0f) return vec4(0.0f);
  return exp(-(texture(transmittance_texture, vec3(ground_uv, float(layer))) +
               band.fog_extinction * fog_sun_column)) *
         ground_fraction;
}

// The ground's and the sun disk's radiance from transmittances already known (the
// march's view transmittance, the sunlight's transmittance `sun` at the ground
// point, where the sun's zenith cosine is mu_s_ground).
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

#endif  // ATMOSPHERE_MARCH_GLSL
