// multiple_scattering.glsl -- the multiple-scattering table: light scattered
// more than once, in Hillaire 2020's approximation ("A Scalable and Production
// Ready Sky and Atmosphere Rendering Technique", section 5.5), built once per
// atmosphere and looked up at every node of the view march.
// Rules of the shared source: see geometry.glsl.
//
// What a texel holds. At a point x (altitude h, sun zenith cosine mu_s), let
// L_1(x, w) be the single-scattered radiance (and the directly lit ground)
// arriving along w, computed with an isotropic phase function p_u = 1 / (4 pi)
// for the sunlight. Then
//   L_2(x) = p_u integral_sphere L_1(x, w) dw      (the second order's source
//                                                     per unit scattering)
//   f_ms(x) = p_u integral_sphere integral_ray T(x, y) sigma_s(y) dt dw
// where f_ms is the fraction of light scattered isotropically at x that is
// scattered again before it leaves the atmosphere. Assuming the light around x
// is like the light at x, each further order is f_ms times the one before, and
// the orders from the second on sum to the geometric series
//   Psi_ms(x) = L_2(x) / (1 - f_ms(x))   (W m^-2 sr^-1 nm^-1).
// The march adds sigma_s(x) Psi_ms(x) (isotropic) to the in-scattering at every
// node, in the planet's shadow too: light that has scattered once reaches it.
// The assumption is what makes it cheap and what makes it err: in dense haze,
// at high albedo and at low sun the light around x differs from x's, and the
// ground's reflection is not in f_ms (README: multiple scattering, measured
// against the path tracer).
//
// The assumption fails most for the third order and beyond: against the path
// tracer (earth, from the ground, sun 30 deg) the second order alone errs by
// -6 % and the orders from the third on by -30 %. So the table can be
// iterated: Psi_ms is the fixed point of Psi = L_2 + K[Psi], where K[Psi](x) =
// p_u integral_sphere integral_ray T(x, y) sigma_s(y) Psi(y) dt dw (plus the
// ground, lit by the sky's irradiance of the table's top row, seen through
// T) carries the light one scattering further, exactly in space, isotropic
// at each scattering. Hillaire's table is the start; each iteration (a pass
// of the same cost, reading the previous table at every node) multiplies
// what the start got wrong by K, whose norm is about f_ms (0.1 to 0.4).
//
// Mapping. u = 0.5 + 0.5 mu_s over [-1, 1] (the light field changes smoothly
// with the sun, below the horizon too); v = sqrt(h / thickness), which spends
// the rows where the densities, and so sigma_s Psi_ms, are largest. Texel
// centres on the unit range's ends, as transmittance.glsl's.
//
// The quadrature (per texel): mu_count x phi_count directions, uniform in mu
// on each side of the horizon and in the azimuth from the sun over [0, pi] (the radiance field is mirror
// symmetric about the plane of the zenith and the sun, so that half stands for
// the whole sphere), each marched with `samples` midpoint nodes crowded toward
// the ray's lowest point (as the transmittance table's quadrature), the
// sunlight's transmittance from the transmittance table.
#ifndef ATMOSPHERE_MULTIPLE_SCATTERING_GLSL
#define ATMOSPHERE_MULTIPLE_SCATTERING_GLSL

#include "fog.glsl"
#include "transmittance.glsl"

// The series 1 / (1 - f_ms) is capped at this many times the second order:
// f_ms approaches 1 only in a thick non-absorbing fog, where the approximation
// means nothing anyway, and the cap keeps the table finite there.
const float kMaxMultipleScatteringGain = 100.0f;

// The table is multiple_scattering_height rows of altitude, and one more on
// top: the sky's irradiance on the ground (see compute_multiple_scattering).
float get_multiple_scattering_rows(IN(AtmosphereParameters) atmosphere) {
  return float(atmosphere.multiple_scattering_height + 1);
}

vec2 get_multiple_scattering_uv(IN(AtmosphereParameters) atmosphere, float h, float mu_s) {
  float x_mu_s = clamp(0.5f + 0.5f * mu_s, 0.0f, 1.0f);
  float x_h = sqrt(clamp(h / (atmosphere.top_radius - atmosphere.bottom_radius), 0.0f, 1.0f));
  float rows = get_multiple_scattering_rows(atmosphere);
  return vec2(get_texture_coord_from_unit_range(x_mu_s, atmosphere.multiple_scattering_width),
              (0.5f + x_h * float(atmosphere.multiple_scattering_height - 1)) / rows);
}

// The ground irradiance row's coordinate for the sun at zenith cosine mu_s.
vec2 get_sky_irradiance_uv(IN(AtmosphereParameters) atmosphere, float mu_s) {
  float x_mu_s = clamp(0.5f + 0.5f * mu_s, 0.0f, 1.0f);
  float rows = get_multiple_scattering_rows(atmosphere);
  return vec2(get_texture_coord_from_unit_range(x_mu_s, atmosphere.multiple_scattering_width),
              (rows - 0.5f) / rows);
}

// The altitude (m) and the sun's zenith cosine of the texel whose centre is
// `texel_centre` texels from the table's corner (gl_FragCoord.xy); the top
// row's (the ground's irradiance) are the ground's.
void get_multiple_scattering_texel_h_mu_s(IN(AtmosphereParameters) atmosphere,
                                          vec2 texel_centre, OUT(float) h, OUT(float) mu_s) {
  float x_mu_s =
      (texel_centre.x - 0.5f) / float(max(atmosphere.multiple_scattering_width - 1, 1));
  float x_h = min((texel_centre.y - 0.5f) /
                      float(max(atmosphere.multiple_scattering_height - 1, 1)),
                  1.0f);
  if (texel_centre.y > float(atmosphere.multiple_scattering_height)) x_h = 0.0f;
  mu_s = clamp_cosine(2.0f * x_mu_s - 1.0f);
  h = (atmosphere.top_radius - atmosphere.bottom_radius) * x_h * x_h;
}

// Whether the texel is in the ground irradiance row.
bool is_sky_irradiance_texel(IN(AtmosphereParameters) atmosphere, vec2 texel_centre) {
  return texel_centre.y > float(atmosphere.multiple_scattering_height);
}

// What a texel stores: ln Psi_ms (or ln E for the irradiance row), floored at
// kMinMultipleScatteringLog. Below the horizon the light falls by orders of
// magnitude within a texel of mu_s as the planet's shadow rises, and linear
// interpolation of the values themselves overshot: against the path tracer,
// the zenith at twilight (sun -4 deg, from the ground) erred by +55 % mean at
// 32 texels of mu_s (+10 % at 128); the logarithm falls nearly linearly there.
const float kMinMultipleScatteringLog = -80.0f;
vec4 encode_multiple_scattering(vec4 value) {
  return max(log(max(value, vec4(1e-35f))), vec4(kMinMultipleScatteringLog));
}

// One band's Psi_ms at altitude h (m) for the sun at zenith cosine mu_s, from
// the table; uv from get_multiple_scattering_uv (per node, for every band), or
// the ground's sky irradiance, uv from get_sky_irradiance_uv. A texel at the
// floor is no light.
vec4 get_multiple_scattering(IN(sampler2DArray) multiple_scattering_texture, int layer, vec2 uv) {
  vec4 l = texture(multiple_scattering_texture, vec3(uv, float(layer)));
  return mix(exp(l), vec4(0.0f), lessThanEqual(l, vec4(kMinMultipleScatteringLog + 1.0f)));
}

// The anisotropy of the light that has scattered before, for the Rayleigh
// phase function. A texel also stores k = m2 / m0, the second moment over the
// zenith cosine of the radiance L arriving at x, m2 = integral L mu^2 dw,
// over its integral m0 (1/3 for isotropic light, less where the light
// crowds toward the horizon, as it does low down). For light symmetric about
// the zenith, integral p_R(v . w) L dw = p_u m0 R(mu_v) exactly, with mu_v the
// zenith cosine of the direction v it is scattered into, and
//   R(mu_v) = 3/4 ((3 - k) / 2 + mu_v^2 (3 k - 1) / 2)
// (1 for k = 1/3). The sky scattered by air molecules from the ground at low
// sun (fisheye, sun 2 deg) erred by +2 % at the zenith and -4 % at the horizon
// with isotropic scattering (R = 1): Rayleigh scattering sends the horizon's
// light along the horizon. Mie and the fog stay isotropic (their forward peaks
// would need the light's azimuth too).
vec4 get_rayleigh_anisotropy(vec4 k, float mu_v) {
  return 0.75f * (0.5f * (vec4(3.0f) - k) + (mu_v * mu_v * 0.5f) * (3.0f * k - vec4(1.0f)));
}

// One band's k (see above) from the table at uv (get_multiple_scattering_uv).
vec4 get_multiple_scattering_anisotropy(IN(AtmosphereParameters) atmosphere,
                                        IN(sampler2DArray) multiple_scattering_texture, int layer,
                                        vec2 uv) {
  return texture(multiple_scattering_texture, vec3(uv, float(atmosphere.band_count + layer)));
}

// One band's Psi_ms at altitude h (m), sun zenith cosine mu_s (see above):
// Hillaire's, or with `iterate` L_2 + K[`previous`] (the table of the pass
// before; not read without `iterate`), with the anisotropy k of the light it
// scatters (see get_rayleigh_anisotropy),
// and the irradiance of a horizontal surface there by the light of the sky
// above it (W m^-2 nm^-1), from the same directions: the single-scattered
// light with the media's own phase functions, plus the multiple scattering
// along each direction taken as Psi_ms at the point itself (Psi_ms times the
// integral of cos(theta) T sigma_s over the hemisphere), as the table does not
// exist yet. `with_fog`: the fog medium scatters too, at its plain density (as
// a shadow ray sees it).
void compute_multiple_scattering(IN(AtmosphereParameters) atmosphere, IN(FogParameters) fog,
                                 IN(AtmosphereBand) band, IN(sampler2DArray) transmittance_texture,
                                 IN(sampler2DArray) previous, bool iterate, int layer, float h,
                                 float mu_s, int mu_count, int phi_count, int samples,
                                 bool with_fog, OUT(vec4) psi, OUT(vec4) anisotropy,
                                 OUT(vec4) sky_irradiance) {
  float r = atmosphere.bottom_radius + h;
  float sin_s = safe_sqrt(1.0f - mu_s * mu_s);
  vec4 second_order = vec4(0.0f);
  vec4 transfer = vec4(0.0f);
  vec4 single_irradiance = vec4(0.0f);  // sum of cos(theta) L_1 over the upper directions
  // Sum of cos(theta) T sigma_s over them (iterate: T sigma_s Psi_previous).
  vec4 multiple_irradiance = vec4(0.0f);
  vec4 higher_orders = vec4(0.0f);  // iterate: sum of T sigma_s Psi_previous
  vec4 second_moment = vec4(0.0f);  // sum of mu^2 times the light arriving
  // The zenith cosines: midpoints on each side of the horizon (mu_h), in
  // proportion to each side's range, so that no node straddles the step from
  // the sky's light to the ground's; weights w (the nodes' share of the
  // sphere, summing to 1 with the azimuths), so that p_u integral = sum w.
  float mu_h = -get_horizon_distance(atmosphere, r) / r;
  int ground_count = clamp(int(floor(float(mu_count) * 0.5f * (mu_h + 1.0f) + 0.5f)), 1,
                           max(mu_count - 1, 1));
  int sky_count = max(mu_count - ground_count, 1);
  for (int i = 0; i < ground_count + sky_count; ++i) {
    bool below = i < ground_count;
    float lo = below ? -1.0f : mu_h;
    float range = below ? mu_h + 1.0f : 1.0f - mu_h;
    float count = float(below ? ground_count : sky_count);
    float mu = clamp_cosine(lo + (float(below ? i : i - ground_count) + 0.5f) * range / count);
    float w = 0.5f * range / (count * float(phi_count));
    float sin_mu = safe_sqrt(1.0f - mu * mu);
    bool ground = ray_intersects_ground(atmosphere, r, mu);
    float length = distance_to_nearest_atmosphere_boundary(atmosphere, r, mu, ground);
    // The nodes: midpoints in s of t = t_p -+ l s^2 on the parts before and after
    // the perigee t_p (a ray that meets the ground has its perigee beyond it).
    float t_p = clamp(-r * mu, 0.0f, length);
    // (samples >= 2, so each part that exists gets a node.)
    int near_count = t_p > 0.0f ? (t_p < length ? samples / 2 : samples) : 0;
    int far_count = samples - near_count;
    for (int j = 0; j < phi_count; ++j) {
      float phi = (float(j) + 0.5f) * kPi / float(phi_count);
      float nu = clamp_cosine(mu * mu_s + sin_mu * sin_s * cos(phi));
      float phase_r = rayleigh_phase_function(nu);
      float phase_m = mie_phase_function(atmosphere, nu);
      float phase_f = with_fog ? henyey_greenstein_phase_function(fog.g, nu) : 0.0f;
      vec4 tau = vec4(0.0f);
      vec4 sunlit_scattering = vec4(0.0f);
      vec4 scattering_sum = vec4(0.0f);
      vec4 scattered_before = vec4(0.0f);  // iterate: integral of T sigma_s Psi_previous
      for (int k = 0; k < samples; ++k) {
        bool near = k < near_count;
        float s = near ? 1.0f - (float(k) + 0.5f) / float(near_count)
                       : (float(k - near_count) + 0.5f) / float(max(far_count, 1));
        float part = near ? t_p : length - t_p;
        float t = near ? t_p - part * s * s : t_p + part * s * s;
        float dt = 2.0f * part * s / float(near ? near_count : max(far_count, 1));
        float r_t = clamp_radius(atmosphere, radius_at_distance(r, mu, t));
        float h_t = max(altitude_at_distance(h, r, mu, t), 0.0f);
        vec3 rho = get_densities(atmosphere, h_t);
        float rho_fog = with_fog ? get_profile_density(fog.profile, h_t) : 0.0f;
        vec4 extinction = get_extinction(band, rho) + band.fog_extinction * rho_fog;
        vec4 scattering = band.rayleigh_scattering * rho.x + band.mie_scattering * rho.y +
                          band.fog_scattering * rho_fog;
        vec4 view = exp(-(tau + 0.5f * dt * extinction));
        tau += dt * extinction;
        float mu_s_t = cosine_at_distance(r, mu_s, nu, t, r_t);
        float visible = get_sun_visible_fraction(atmosphere, r_t, mu_s_t);
        vec4 sun = vec4(0.0f);
        if (visible > 0.0f) {
          vec4 tau_sun = get_optical_depth_to_top_atmosphere_boundary(
              atmosphere, transmittance_texture, layer, r_t, mu_s_t);
          if (with_fog) {
            tau_sun += band.fog_extinction *
                       get_fog_column(fog.profile, r_t, h_t, mu_s_t,
                                      distance_to_top_atmosphere_boundary(atmosphere, r_t, mu_s_t));
          }
          sun = exp(-tau_sun) * visible;
        }
        vec4 phased = band.rayleigh_scattering * (rho.x * phase_r) +
                      band.mie_scattering * (rho.y * phase_m) +
                      band.fog_scattering * (rho_fog * phase_f);
        sunlit_scattering += view * phased * sun * dt;
        scattering_sum += view * scattering * dt;
        if (iterate) {
          vec2 uv = get_multiple_scattering_uv(atmosphere, h_t, mu_s_t);
          vec4 rayleigh =
              get_rayleigh_anisotropy(get_multiple_scattering_anisotropy(atmosphere, previous, layer, uv),
                                      cosine_at_distance(r, mu, 1.0f, t, r_t));
          scattered_before += view *
                              (scattering + band.rayleigh_scattering * (rho.x * (rayleigh - 1.0f))) *
                              get_multiple_scattering(previous, layer, uv) * dt;
        }
      }
      vec4 l = band.solar_irradiance * sunlit_scattering;
      if (ground) {
        float bottom = atmosphere.bottom_radius;
        float mu_s_ground = cosine_at_distance(r, mu_s, nu, length, bottom);
        if (iterate) {
          // The ground lit by the sky too (the previous table's irradiance row).
          scattered_before += exp(-tau) * band.ground_albedo * (1.0f / kPi) *
                              get_multiple_scattering(
                                  previous, layer, get_sky_irradiance_uv(atmosphere, mu_s_ground));
        }
        float visible = get_sun_visible_fraction(atmosphere, bottom, mu_s_ground);
        if (visible > 0.0f) {
          vec4 tau_sun = get_optical_depth_to_top_atmosphere_boundary(
              atmosphere, transmittance_texture, layer, bottom, mu_s_ground);
          if (with_fog) {
            tau_sun += band.fog_extinction *
                       get_fog_column(
                           fog.profile, bottom, 0.0f, mu_s_ground,
                           distance_to_top_atmosphere_boundary(atmosphere, bottom, mu_s_ground));
          }
          l += exp(-tau) * band.ground_albedo * (1.0f / kPi) * band.solar_irradiance *
               exp(-tau_sun) * (visible * max(mu_s_ground, 0.0f));
        }
      }
      second_order += l * w;
      transfer += scattering_sum * w;
      higher_orders += scattered_before * w;
      second_moment += (l + scattered_before) * (w * mu * mu);
      if (mu > 0.0f) {
        single_irradiance += l * (mu * w);
        multiple_irradiance += (iterate ? scattered_before : scattering_sum) * (mu * w);
      }
    }
  }
  // The sums are p_u times the sphere's integrals (each node with its mirror
  // image stands for 4 pi w sr); an irradiance is 4 pi times its sum.
  // k = m2 / m0 (1/3 where no light arrives); Hillaire's start takes the
  // shape of the single-scattered light for all orders.
  vec4 arriving = second_order + higher_orders;
  anisotropy = mix(second_moment / max(arriving, vec4(1e-35f)), vec4(1.0f / 3.0f),
                   lessThanEqual(arriving, vec4(0.0f)));
  if (iterate) {
    psi = arriving;
    sky_irradiance = (single_irradiance + multiple_irradiance) * (4.0f * kPi);
    return;
  }
  psi = second_order / max(vec4(1.0f) - transfer, vec4(1.0f / kMaxMultipleScatteringGain));
  sky_irradiance = (single_irradiance + psi * multiple_irradiance) * (4.0f * kPi);
}

#endif  // ATMOSPHERE_MULTIPLE_SCATTERING_GLSL
