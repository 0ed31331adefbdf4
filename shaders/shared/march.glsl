// march.glsl -- the view march: single scattering (and fog) along a view ray,
// for every band, shared by every pass and by the CPU.
// Rules of the shared source: see geometry.glsl.
#ifndef ATMOSPHERE_MARCH_GLSL
#define ATMOSPHERE_MARCH_GLSL

#include "colour.glsl"
#include "fog.glsl"
#include "geometry.glsl"
#include "media.glsl"
#include "multiple_scattering.glsl"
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
//  - at twilight the ray is also cut where it enters and leaves the planet's
//    shadow (get_view_march_shadow). The sun is a point there, as in the
//    reference integrator: the sunlight steps from zero to the grazing shadow
//    ray's transmittance (e^-3 at 680 nm, far less in the blue) at the edge and
//    rises steeply beyond it. Each of the up to four pieces gets its own
//    segments (get_view_march_pieces) and nodes (get_view_march_node_distance),
//    so that a node sits on each edge, and that node takes the sunlight of its
//    sunlit side only: the step is integrated exactly, and on each piece the
//    integrand is smooth. Before, the nodes ignored the shadow and the sunlight
//    was spread over the sun's disk (its visible fraction), a penumbra a sun
//    diameter wide: against the reference with 4x its nodes the march erred by
//    up to +18% on the limb from 100 km looking away from a sun 3 deg down, and
//    by +48% from 9 km, 2 deg up, even with 2048 intervals, since that ray runs
//    along the shadow's edge inside the penumbra (tests/test_twilight.cpp; the
//    sweep there, sun -8 to 2 deg and views around the horizon, had 339 of
//    1980 rays beyond 2%; now none, worst 1.2%; atmosphere-compare's sky images,
//    sun -6, -4, -2 deg from 0, 1 and 10 km, 48 GPU wavelengths as the
//    reference's: worst p99 luminance error 2.8% and max 291% before, 0.36%
//    and 1.5% now). It costs nothing measurable: the sky pass's instruction
//    count (callgrind over llvmpipe, sun 15 deg, RGB 1280x720 and spectral
//    640x360) changed by -1% and +0.4%, and llvmpipe runs the same count at any
//    sun elevation (both sides of every branch);
//  - everything that does not depend on wavelength is computed once per node: the
//    radius, the sun's cosine, the three densities, whether the intervals beside
//    the node are sunlit, the sun's table coordinate (or, with shadow_march, the
//    shadow ray's column densities);
//  - the view transmittance T(x_0, x_t) = exp(-sum_i beta_i C_i(t)) comes from the
//    column densities C(t) (m) of the three media accumulated along the march on
//    the same nodes (get_view_march_column; Hillaire 2020 accumulates the optical
//    depth along his march likewise), instead of the difference of two table
//    values: no lookups, wavelength independent, and as accurate for rays that
//    meet the ground as for the others, where the table difference tau(b) -
//    tau(a) loses the small optical depth of a short path to the large ones of
//    the reversed rays;
//  - the in-scattering integral uses Simpson's rule wherever the segments allow
//    it and the fog is thin (march_view_ray), and otherwise a trapezoid rule
//    fitted to the fog's exponential attenuation (get_view_march_band_radiance):
//    fog of any density on any node spacing.

// The part of the view ray [0, length] from (r, mu) at altitude h (exact, see
// altitude_at_distance) inside the planet's shadow, the sun at zenith cosine
// mu_s and cosine nu to the ray, as (enter, leave), clamped to the ray; enter >=
// leave when the ray is sunlit throughout. The sun is a point, as in the
// reference integrator: a point x is in the shadow when its ray toward the sun
// meets the ground, i.e. when it is behind the terminator plane (x . s < 0) and
// within the planet's radius R of the axis through the centre along the sun
// (|x|^2 - (x . s)^2 < R^2). Along the ray, |x|^2 = r^2 + 2 r mu t + t^2 and
// x . s = r mu_s + t nu, so the ray is within R of the axis between the roots of
//   a t^2 + 2 b t + c = 0,  a = 1 - nu^2,  b = r (mu - mu_s nu),
//   c = r^2 - R^2 - (r mu_s)^2 = h (r + R) - (r mu_s)^2
// (the difference of squared radii as a product, as in geometry.glsl), taken in
// the stable form q = -(b + sign(b) sqrt(b^2 - a c)), roots q / a and c / q (a
// ray along the axis has a = 0 and only the root c / q). The ray crosses the
// terminator plane within that cylinder only inside the planet, beyond the end of
// a view ray, so x . s has one sign on the clamped interval: its midpoint's.
vec2 get_view_march_shadow(IN(AtmosphereParameters) atmosphere, float r, float h, float mu,
                           float mu_s, float nu, float length) {
  float a = (1.0f - nu) * (1.0f + nu);
  float b = r * (mu - mu_s * nu);
  float rmu_s = r * mu_s;
  float c = h * (r + atmosphere.bottom_radius) - rmu_s * rmu_s;
  float discriminant = b * b - a * c;
  // No real roots: outside the cylinder throughout, except on a ray along the
  // axis (a = b = 0, e.g. from the ground straight away from the sun), whose
  // distance to the axis is constant: inside it throughout when c < 0.
  if (discriminant <= 0.0f) {
    bool inside = a <= 0.0f && c < 0.0f && rmu_s + 0.5f * length * nu < 0.0f;
    return inside ? vec2(0.0f, length) : vec2(0.0f);
  }
  float q = b >= 0.0f ? -(b + sqrt(discriminant)) : sqrt(discriminant) - b;
  float t0 = q / max(a, 1e-30f);
  float t1 = c / q;
  float enter = clamp(min(t0, t1), 0.0f, length);
  float leave = clamp(max(t0, t1), 0.0f, length);
  return rmu_s + 0.5f * (enter + leave) * nu < 0.0f ? vec2(enter, leave) : vec2(0.0f);
}

// Whether distance t along the ray is strictly inside its shadow interval.
bool is_in_view_march_shadow(vec2 shadow, float t) { return shadow.x < t && t < shadow.y; }

// The march's pieces. The ray [0, length] is cut at the perigee t_p and at the
// shadow's edges into the pieces [0, ends.x], [ends.x, ends.y], [ends.y, ends.z],
// [ends.z, ends.w = length], some of them empty (without a shadow: [0, t_p] and
// [t_p, length], the near and far parts). Each non-empty piece gets one of the
// `segments` segments of `samples_per_segment` intervals, and the others are
// shared out in proportion to the pieces' weights (by largest remainder):
// without a shadow all weigh the same, as the near and far
// parts always have (4 + 4 segments at the default 32 intervals); with one,
// each weighs the square root of its length. Measured over the sweep of
// tests/test_twilight.cpp (sun -8 to 2 deg, views around the horizon from 0 m
// to 100 km, 32 intervals): with equal shares, a 16 km sunlit piece at the
// camera got as many nodes as the 716 km one beyond the shadow that holds the
// light (worst error 5.8%); in proportion to the lengths, the short piece at the
// camera, which holds most of the blue light of a ray along the horizon, got too
// few (9%); the square root: 1.3%. `last` is the index of each piece's last node
// (piece k's nodes are last[k - 1] .. last[k]; the node on a cut is shared).
void get_view_march_pieces(float t_p, vec2 shadow, float length, int segments,
                           int samples_per_segment, OUT(vec4) ends, OUT(ivec4) last) {
  bool shadowed = shadow.x < shadow.y;
  float enter = shadowed ? shadow.x : t_p;
  float leave = shadowed ? shadow.y : t_p;
  ends = vec4(min(t_p, enter), clamp(t_p, enter, leave), max(t_p, leave), length);
  vec4 lengths = ends - vec4(0.0f, ends.x, ends.y, ends.z);
  // A ray of length 0 still gets one piece (its nodes all at 0).
  vec4 used = vec4(greaterThan(lengths, vec4(0.0f)));
  if (length <= 0.0f) used.w = 1.0f;
  vec4 weights = shadowed ? sqrt(lengths) : used;
  int count = int(used.x + used.y + used.z + used.w);
  vec4 shares = float(max(segments - count, 0)) * weights /
                max(weights.x + weights.y + weights.z + weights.w, 1e-30f);
  ivec4 units = ivec4(used + floor(shares));
  vec4 remainders = shares - floor(shares);
  for (int n = units.x + units.y + units.z + units.w; n < segments; ++n) {
    int largest = 0;
    for (int k = 1; k < 4; ++k) {
      if (remainders[k] > remainders[largest]) largest = k;
    }
    units[largest] += 1;
    remainders[largest] = -1.0f;
  }
  last.x = units.x * samples_per_segment;
  last.y = last.x + units.y * samples_per_segment;
  last.z = last.y + units.z * samples_per_segment;
  last.w = last.z + units.w * samples_per_segment;
}

// (j / (K n))^2, with the square interpolated linearly between the segment
// boundaries k / K: node j of a part of K segments of n intervals each, as a
// fraction of the part's length from the end its nodes crowd toward.
float get_view_march_part_fraction(int j, int part_segments, int samples_per_segment) {
  int k = min(j / samples_per_segment, part_segments - 1);
  float f = float(j - k * samples_per_segment) / float(samples_per_segment);
  float fk = float(k);
  return (fk * fk + f * (2.0f * fk + 1.0f)) / float(part_segments * part_segments);
}

// The distance from the ray's start of node i in [0, last.w] of the pieces
// (ends, last) from get_view_march_pieces, in increasing order. A piece before
// the perigee crowds its nodes toward its far end, one after it toward its near
// end: toward the perigee, and for a piece beyond the shadow, toward the edge
// where the ray leaves it, the lowest and densest part of the piece, where the
// sunlight rises steeply from the grazing shadow ray's transmittance (from 22 m,
// sun -0.4 deg, looking along the horizon out of the shadow: 5.6% at 440 nm with
// uniform nodes there, 0.5% crowded). Only a sunlit piece that starts at the
// camera keeps uniform nodes when the ray meets the shadow: it ends where the
// ray descends into the shadow or at the perigee, and the sunlight fading
// toward the shadow offsets the density rising toward the perigee, while the
// view's attenuation puts much of the blue light close to the camera (from 9 km,
// sun -1 deg, looking along the horizon: 25% at 440 nm crowded toward its end,
// 1.0% uniform).
float get_view_march_node_distance(float t_p, vec2 shadow, vec4 ends, ivec4 last,
                                   int samples_per_segment, int i) {
  // The piece of node i (a node on a cut ends the piece before it), chosen by
  // selects rather than by indexing the vectors with a computed index, which
  // llvmpipe runs per lane at every node.
  bool b1 = i > last.x;
  bool b2 = i > last.y;
  bool b3 = i > last.z;
  float start = b3 ? ends.z : (b2 ? ends.y : (b1 ? ends.x : 0.0f));
  float end = b3 ? ends.w : (b2 ? ends.z : (b1 ? ends.y : ends.x));
  int first = b3 ? last.z : (b2 ? last.y : (b1 ? last.x : 0));
  int final_node = b3 ? last.w : (b2 ? last.z : (b1 ? last.y : last.x));
  int intervals = final_node - first;
  int part_segments = max(intervals / samples_per_segment, 1);
  bool even = start <= 0.0f && shadow.x < shadow.y && !(shadow.x <= 0.0f && end <= shadow.y);
  if (even) {
    part_segments = 1;
    samples_per_segment = max(intervals, 1);
  }
  // One fraction for either direction: from the far end before the perigee,
  // from the near end after it.
  bool before_perigee = end <= t_p;
  float fraction = get_view_march_part_fraction(before_perigee ? final_node - i : i - first,
                                                part_segments, samples_per_segment);
  return before_perigee ? end - (end - start) * fraction : start + (end - start) * fraction;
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

// The wavelength-independent part of the sunlight reaching a sunlit node at
// (r_t, mu_s_t): the table coordinate `sun_uv`, or with shadow_march the column
// densities `sun_column` (m) along the shadow ray to the top with
// `shadow_samples` intervals. On the shadow's edge the sun is on the node's
// horizon, and rounding may put mu_s_t a little below it: the table's mapping
// clamps such a direction to the horizon, and so does the shadow ray here.
void get_view_march_sunlight(IN(AtmosphereParameters) atmosphere, float r_t, float mu_s_t,
                             bool shadow_march, int shadow_samples, OUT(vec2) sun_uv,
                             OUT(vec3) sun_column) {
  sun_uv = vec2(0.0f);
  sun_column = vec3(0.0f);
  if (shadow_march) {
    float cos_h = -get_horizon_distance(atmosphere, r_t) / r_t;
    sun_column = compute_column_density_to_top_atmosphere_boundary(
        atmosphere, r_t, max(mu_s_t, cos_h), shadow_samples);
  } else {
    sun_uv = get_transmittance_texture_uv_from_r_mu(atmosphere, r_t, mu_s_t);
  }
}

// One band's optical depth along the shadow ray from get_view_march_sunlight's
// outputs (the table's, or the marched one).
vec4 get_sun_optical_depth_of_band(IN(AtmosphereBand) band,
                                   IN(sampler2DArray) transmittance_texture, int layer,
                                   bool shadow_march, vec2 sun_uv, vec3 sun_column) {
  if (shadow_march) return get_extinction(band, sun_column);
  return texture(transmittance_texture, vec3(sun_uv, float(layer)));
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

// Whether the march adds the light scattered more than once (the
// multiple-scattering table): a compile-time constant on the GPU, as the fog's
// (llvmpipe would look the table up at every node either way); on the CPU, the
// view's flag; off in a GPU program that does not say.
#ifdef ATMOSPHERE_CPP
#define ATMOSPHERE_MULTIPLE_SCATTERING (u_view.multiple_scattering != 0)
#elif !defined(ATMOSPHERE_MULTIPLE_SCATTERING)
#define ATMOSPHERE_MULTIPLE_SCATTERING false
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
// nm^-1), and, for Simpson's correction, `integrand`, the atmosphere's
// in-scattering of sunlight per unit length there (with the fog's
// transmittance), and `ms_integrand`, its in-scattering of the light that has
// scattered before (multiple_scattering.glsl; zero without it). rho and column:
// the atmosphere's densities and its column densities from the start; the
// sun's table coordinate or marched column and fog column (see
// get_view_march_sunlight); `sun_sides`, 1 where the interval left (x) and right
// (y) of the node is sunlit and 0 where it is in the planet's shadow (a node in
// the shadow has neither, one on its edge one: the step in the sunlight is
// integrated exactly); the phase functions (Rayleigh, Mie, fog) at nu; the
// lengths of the intervals left and right of the node; the fog's view columns
// at nodes i - 1, i, i + 1 (with_fog: the fog medium is on); `ms`, the band's
// Psi_ms at the node (zero without multiple scattering), which the shadow does
// not switch off and which the fog scatters as it scatters its ambient light,
// and `ms_rayleigh`, its Rayleigh scattering's anisotropy factor R(mu_v)
// (multiple_scattering.glsl).
// The view transmittance exp(-beta . C) comes from the columns accumulated along
// the march (no lookups; Hillaire 2020 does likewise), the sunlight's from the
// table (or the shadow march) times the fog's along the sun ray; without fog
// and multiple scattering one exponential serves both.
void get_view_march_band_radiance(IN(AtmosphereBand) band, IN(sampler2DArray) transmittance_texture,
                                  int layer, bool shadow_march, vec3 rho, vec3 column, vec2 sun_uv,
                                  vec2 sun_sides, vec3 sun_column, float fog_sun_column,
                                  vec3 phases, float h_left, float h_right, bool with_fog,
                                  vec3 fog_columns, bool multiple_scattering, vec4 ms,
                                  vec4 ms_rayleigh, OUT(vec4) weighted, OUT(vec4) integrand,
                                  OUT(vec4) ms_integrand) {
  vec4 scattering = band.rayleigh_scattering * (rho.x * phases.x) +
                    band.mie_scattering * (rho.y * phases.y);
  vec4 tau_view = get_extinction(band, column);
  float sunlit = max(sun_sides.x, sun_sides.y);
  vec4 tau_sun = vec4(0.0f);
  if (sunlit > 0.0f) {
    tau_sun = get_sun_optical_depth_of_band(band, transmittance_texture, layer, shadow_march,
                                            sun_uv, sun_column) +
              band.fog_extinction * fog_sun_column;
  }
  ms_integrand = vec4(0.0f);
  if (!with_fog && !multiple_scattering) {
    integrand = exp(-(tau_view + tau_sun)) * (band.solar_irradiance * sunlit) * scattering;
    weighted = integrand * (0.5f * (h_left * sun_sides.x + h_right * sun_sides.y));
    return;
  }
  vec4 view = exp(-tau_view);
  vec4 sun = sunlit > 0.0f ? exp(-tau_sun) * band.solar_irradiance : vec4(0.0f);
  vec4 f = view * sun * scattering;
  if (multiple_scattering) {
    ms_integrand =
        view * (band.rayleigh_scattering * (rho.x * ms_rayleigh) + band.mie_scattering * rho.y) * ms;
  }
  if (!with_fog) {
    integrand = f;
    weighted = f * (0.5f * (h_left * sun_sides.x + h_right * sun_sides.y)) +
               ms_integrand * (0.5f * (h_left + h_right));
    return;
  }
  vec4 q_sun = view * sun * phases.z;
  vec4 q_ambient = view * (band.fog_ambient_radiance + ms);
  float c_left = fog_columns.y - fog_columns.x;
  float c_right = fog_columns.z - fog_columns.y;
  vec4 fog_here = exp(-band.fog_extinction * fog_columns.y);
  vec4 left = exp(-band.fog_extinction * fog_columns.x) *
              get_fitted_weight_of_end(band.fog_extinction * c_left);
  vec4 right = fog_here * get_fitted_weight_of_start(band.fog_extinction * c_right);
  vec4 left_sun = left * sun_sides.x;
  vec4 right_sun = right * sun_sides.y;
  weighted = f * (h_left * left_sun + h_right * right_sun) +
             ms_integrand * (h_left * left + h_right * right) +
             band.fog_scattering * (q_sun * (c_left * left_sun + c_right * right_sun) +
                                    q_ambient * (c_left * left + c_right * right));
  integrand = f * fog_here;
  ms_integrand *= fog_here;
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
// even nodes) across which the fog is thin gets Simpson's rule instead: error
// h^4 / (180 H^4) per scale height H where the trapezoid errs by h^2 / (12
// H^2), e.g. 0.05% instead of 1.7% of the aerosols' in-scattering on a zenith
// ray from the ground with 8 x 4 intervals. Simpson minus trapezoid is h / 6
// (-g_0 + 2 g_1 - g_2); it collects in `pending` over the pair and joins the
// sum at the pair's last node if the pair qualified. Other pairs keep the base
// rule. No pair straddles the shadow's edge (the pieces start at even nodes),
// so the sunlight is smooth on every pair, even where the shadow ray grazes the
// ground and the sunlight changes by large factors from node to node: there
// Simpson's rule still errs far less than the trapezoid (an integrand falling
// by e^-2 per interval: +6% against +31% over a pair). Simpson's rule had been
// kept to where the sun stood 11 disk radii above a node's horizon, because
// the penumbra's kink made it err more than the trapezoid rule nearer; over the
// sweep of tests/test_twilight.cpp that limit now costs 11.6% at worst against
// 1.2% without it (the sun 1 deg down, from 9 km along the horizon at 440 nm).
//
// Written as one function with its state in local variables, not as a state
// struct passed to step functions: Mesa copies struct arguments, and llvmpipe
// ran the struct-and-steps form of this loop 1.7x slower (measured,
// bench_sky_pass, RGB, single-threaded CPU time). Every caller (both passes, the
// CPU and the tests) runs this function.
vec3 march_view_ray(ATMOSPHERE_UNIFORMS_PARAMS IN(sampler2DArray) transmittance_texture,
                    IN(sampler2DArray) multiple_scattering_texture, IN(ViewRay) ray,
                    float segment_length, OUT(ViewMarchColumns) columns) {
  // Read from the uniform buffer once per ray: llvmpipe reloads a uniform
  // buffer's values at every use.
  AtmosphereParameters atmosphere = u_atmosphere.atmosphere;
  bool shadow_march = u_view.shadow_march != 0;
  float length = max(segment_length, 0.0f);
  int segments = min(kViewSegments, u_view.view_samples);
  int samples_per_segment = max(u_view.view_samples / segments, 1);
  float t_p = clamp(-ray.r * ray.mu, 0.0f, length);
  vec2 shadow = get_view_march_shadow(atmosphere, ray.r, ray.h, ray.mu, ray.mu_s, ray.nu, length);
  vec4 piece_ends;
  ivec4 piece_last;
  get_view_march_pieces(t_p, shadow, length, segments, samples_per_segment, piece_ends, piece_last);
  int intervals = piece_last.w;
  bool simpson = samples_per_segment % 2 == 0;
  bool with_fog = ATMOSPHERE_FOG_MEDIUM;
  bool multiple_scattering = ATMOSPHERE_MULTIPLE_SCATTERING;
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
    float t_next = i < intervals ? get_view_march_node_distance(t_p, shadow, piece_ends, piece_last,
                                                                samples_per_segment, i + 1)
                                 : t;
    float r_next = clamp_radius(atmosphere, radius_at_distance(ray.r, ray.mu, t_next));
    float h_next = max(altitude_at_distance(ray.h, ray.r, ray.mu, t_next), 0.0f);
    vec3 rho_next = get_densities(atmosphere, h_next);
    column = get_view_march_column(column, i, samples_per_segment, t - t_prev, rho_prev2, rho_prev,
                                   rho, rho_next);
    if (with_fog) {
      fog_columns.z = get_view_march_fog_column(u_atmosphere.fog, fog_start, fog_r, fog_h, fog_mu, t_next);
    }
    // The sunlight at node i, on its intervals outside the planet's shadow.
    float mu_s_t = cosine_at_distance(ray.r, ray.mu_s, ray.nu, t, r_t);
    vec2 sun_sides = vec2(is_in_view_march_shadow(shadow, 0.5f * (t_prev + t)) ? 0.0f : 1.0f,
                          is_in_view_march_shadow(shadow, 0.5f * (t + t_next)) ? 0.0f : 1.0f);
    bool sunlit = sun_sides.x + sun_sides.y > 0.0f;
    vec2 sun_uv = vec2(0.0f);
    vec3 sun_column = vec3(0.0f);
    if (sunlit) {
      get_view_march_sunlight(atmosphere, r_t, mu_s_t, shadow_march, u_view.shadow_samples, sun_uv,
                              sun_column);
    }
    float fog_sun_column = 0.0f;
    if (with_fog && sunlit) {
      fog_sun_column =
          get_fog_column(u_atmosphere.fog.profile, r_t, h_t, mu_s_t,
                         distance_to_top_atmosphere_boundary(atmosphere, r_t, mu_s_t));
    }
    float h_left = t - t_prev;
    float h_right = t_next - t;
    vec2 ms_uv = vec2(0.0f);
    float mu_v_t = 0.0f;  // the view ray's zenith cosine at the node
    if (multiple_scattering) {
      ms_uv = get_multiple_scattering_uv(atmosphere, h_t, mu_s_t);
      mu_v_t = cosine_at_distance(ray.r, ray.mu, 1.0f, t, r_t);
    }
    vec4 weighted = vec4(0.0f);
    vec4 integrand = vec4(0.0f);
    vec4 ms_integrand = vec4(0.0f);
    if (sunlit || with_fog || multiple_scattering) {
      for (int k = 0; k < ATMOSPHERE_BAND_COUNT; ++k) {
        vec4 ms = vec4(0.0f);
        vec4 ms_rayleigh = vec4(1.0f);
        if (multiple_scattering) {
          ms = get_multiple_scattering(multiple_scattering_texture, k, ms_uv);
          ms_rayleigh = get_rayleigh_anisotropy(
              get_multiple_scattering_anisotropy(atmosphere, multiple_scattering_texture, k, ms_uv),
              mu_v_t);
        }
        vec4 band_weighted;
        vec4 band_integrand;
        vec4 band_ms_integrand;
        get_view_march_band_radiance(u_atmosphere.bands[k], transmittance_texture, k, shadow_march,
                                     rho, column, sun_uv, sun_sides, sun_column, fog_sun_column,
                                     phases, h_left, h_right, with_fog, fog_columns,
                                     multiple_scattering, ms, ms_rayleigh, band_weighted,
                                     band_integrand, band_ms_integrand);
        weighted += vec4(get_band_radiance_rgb(u_atmosphere.colours[k], band_weighted), 0.0f);
        integrand += vec4(get_band_radiance_rgb(u_atmosphere.colours[k], band_integrand), 0.0f);
        if (multiple_scattering) {
          ms_integrand +=
              vec4(get_band_radiance_rgb(u_atmosphere.colours[k], band_ms_integrand), 0.0f);
        }
      }
    }
    sum += weighted;
    if (simpson) {
      if (i % 2 == 1) {
        pending += (integrand + ms_integrand) * (h_left / 3.0f);
      } else {
        // A node on the shadow's edge ends a pair on one side and starts one on
        // the other: each sees the sunlight on its own side only (zero in the
        // shadow), as the base rule does; the light scattered before is smooth
        // across the edge.
        pending += (integrand * sun_sides.x + ms_integrand) * (-h_left / 6.0f);
        bool fog_thin =
            (fog_columns.y - pair_fog_column) * u_atmosphere.fog.max_extinction <= kSimpsonMaxFogOpticalDepth;
        if (i > 0 && fog_thin) sum += pending;
        pending = (integrand * sun_sides.y + ms_integrand) * (-h_right / 6.0f);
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
// (ground_uv, ground_fraction from get_sun_visible_fraction) and the fog's (its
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
