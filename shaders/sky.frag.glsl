#version 330 core
// The sky pass: single scattering along each pixel's view ray, per band of four
// wavelengths, accumulated into linear sRGB (cd m^-2) with per-wavelength weights
// (CIE 1931 XYZ through colour.h's spectrum_to_xyz_weights, times the XYZ ->
// linear sRGB matrix, folded together on the CPU).
//
// Defines inserted by the renderer after the #version line:
//   ATMOSPHERE_BANDS  the number of bands (texture layers), >= 1
#include "atmosphere_functions.glsl"

uniform AtmosphereParameters u_atmosphere;
uniform AtmosphereBand u_bands[ATMOSPHERE_BANDS];
// Linear sRGB weight of each wavelength lane, per band.
uniform vec4 u_weight_r[ATMOSPHERE_BANDS];
uniform vec4 u_weight_g[ATMOSPHERE_BANDS];
uniform vec4 u_weight_b[ATMOSPHERE_BANDS];
// Optical depth to the top, one layer per band (see atmosphere_functions.glsl).
uniform sampler2DArray u_transmittance;

// Camera, as atmosphere/camera.h defines it. Model 0 perspective, 1 fisheye,
// 2 equirect.
uniform int u_camera_model;
uniform vec2 u_image_size;  // the camera's width and height, pixels
uniform vec4 u_viewport;    // x, y, width, height of the target viewport, pixels
// Perspective: the view's forward, right and up vectors and tan(fov / 2).
uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform float u_tan_half_fov;
uniform float u_yaw;        // equirect: azimuth of the image centre, rad
uniform float u_camera_radius;  // planet-centred radius of the camera, m
uniform vec3 u_sun_direction;   // unit, toward the sun, camera's world frame

uniform int u_view_samples;
uniform int u_shadow_samples;
uniform bool u_shadow_march;
uniform bool u_sun_disk;
uniform bool u_ground;
uniform int u_output;       // 0 linear, 1 tone-mapped sRGB, 2 view direction
uniform float u_exposure;   // cd^-1 m^2

out vec4 frag_colour;

// Segments of the view ray (see main); u_view_samples is the total number of
// trapezoid intervals, split evenly between them.
const int kViewSegments = 8;

// camera.h's view_direction for image position (x, y) in pixels from the top-left
// corner. Returns false outside a fisheye's circle.
bool view_direction(vec2 pixel, out vec3 direction) {
  float w = u_image_size.x;
  float h = u_image_size.y;
  direction = vec3(0.0f, 0.0f, 1.0f);
  if (u_camera_model == 0) {
    float sx = (2.0f * pixel.x / w - 1.0f) * u_tan_half_fov;
    float sy = (1.0f - 2.0f * pixel.y / h) * u_tan_half_fov * h / w;
    direction = normalize(u_forward + sx * u_right + sy * u_up);
    return true;
  }
  if (u_camera_model == 1) {
    // Equidistant all-sky fisheye: the zenith angle grows linearly with the
    // distance from the centre, pi/2 on the inscribed circle; azimuth
    // atan2(-dx, -dy) puts +x up and +y left.
    float radius = 0.5f * min(w, h);
    float dx = (pixel.x - 0.5f * w) / radius;
    float dy = (pixel.y - 0.5f * h) / radius;
    float rho = sqrt(dx * dx + dy * dy);
    if (rho > 1.0f) return false;
    float zenith_angle = rho * 0.5f * kPi;
    float s = sin(zenith_angle);
    // (cos az, sin az) = (-dy, -dx) / rho, written without atan2 (undefined at 0).
    vec2 horizontal = rho > 0.0f ? vec2(-dy, -dx) / rho : vec2(1.0f, 0.0f);
    direction = vec3(s * horizontal, cos(zenith_angle));
    return true;
  }
  float azimuth = u_yaw + kPi - 2.0f * kPi * pixel.x / w;
  float elevation = 0.5f * kPi - kPi * pixel.y / h;
  direction = vec3(cos(elevation) * cos(azimuth), cos(elevation) * sin(azimuth), sin(elevation));
  return true;
}

float srgb_encode(float x) {
  x = clamp(x, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * pow(x, 1.0f / 2.4f) - 0.055f;
}

void main() {
  vec2 frag = gl_FragCoord.xy - u_viewport.xy;
  vec2 pixel = vec2(frag.x * u_image_size.x / u_viewport.z,
                    (u_viewport.w - frag.y) * u_image_size.y / u_viewport.w);
  vec3 dir;
  if (!view_direction(pixel, dir)) {
    frag_colour = vec4(0.0f);
    return;
  }
  if (u_output == 2) {
    frag_colour = vec4(dir, 1.0f);
    return;
  }
  // The camera stands on the planet's +z axis, so the local zenith is +z.
  float r = u_camera_radius;
  float mu = dir.z;
  float mu_s = u_sun_direction.z;
  float nu = clamp_cosine(dot(dir, u_sun_direction));
  // A camera above the atmosphere: start where the ray enters it.
  float offset;
  bool in_atmosphere = move_to_top_atmosphere_boundary(u_atmosphere, r, mu, offset);
  if (offset > 0.0f) {
    mu_s = cosine_at_distance(u_camera_radius, mu_s, nu, offset, r);
  }
  r = clamp_radius(u_atmosphere, r);

  vec3 rgb = vec3(0.0f);
  if (!in_atmosphere) {
    // Empty space: only the unattenuated sun disk.
    if (u_sun_disk && nu >= cos(u_atmosphere.sun_angular_radius)) {
      for (int k = 0; k < ATMOSPHERE_BANDS; ++k) {
        vec4 l = get_sun_disk_radiance(u_atmosphere, u_bands[k], vec4(1.0f));
        rgb += vec3(dot(u_weight_r[k], l), dot(u_weight_g[k], l), dot(u_weight_b[k], l));
      }
    }
  } else {
    bool meets_ground = ray_intersects_ground(u_atmosphere, r, mu);
    float distance = distance_to_nearest_atmosphere_boundary(u_atmosphere, r, mu, meets_ground);
    // One march along the view ray for all bands (see "Single scattering in one
    // march for all bands" in atmosphere_functions.glsl): the nodes crowd around
    // the ray's perigee in kViewSegments segments, the geometry, densities and the
    // sun's table coordinate are computed once per node, and the view
    // transmittance comes from the column densities accumulated along the march.
    // compute_single_scattering_marched is the same march for one band.
    int segments = min(kViewSegments, u_view_samples);
    int samples_per_segment = max(u_view_samples / segments, 1);
    float t_p = clamp(-r * mu, 0.0f, distance);
    int near_segments = get_view_march_near_segments(t_p, distance, segments);
    int far_segments = get_view_march_far_segments(t_p, distance, segments);
    int intervals = (near_segments + far_segments) * samples_per_segment;
    bool simpson = samples_per_segment % 2 == 0;
    float rayleigh_phase = rayleigh_phase_function(nu);
    float mie_phase = mie_phase_function(u_atmosphere, nu);
    // The quadrature is linear and its rule (Simpson or trapezoid per pair of
    // intervals) is the same for every band, so the bands' integrands are summed
    // into linear sRGB at each node and a single sum (and Simpson's pending
    // correction) is kept, in .rgb: no per-band accumulators.
    vec4 sum = vec4(0.0f);
    vec4 pending = vec4(0.0f);
    bool pair_lit = false;
    vec3 column = vec3(0.0f);
    // The densities are computed one node ahead, for the column step.
    float t_prev = 0.0f;
    float t = 0.0f;
    float r_t = r;
    vec3 rho = get_densities(u_atmosphere, r_t - u_atmosphere.bottom_radius);
    vec3 rho_prev = rho;
    vec3 rho_prev2 = rho;
    for (int i = 0; i <= intervals; ++i) {
      float t_next = i < intervals
                         ? get_view_march_node_distance(t_p, distance, near_segments,
                                                        far_segments, samples_per_segment, i + 1)
                         : t;
      float r_next = clamp_radius(u_atmosphere, radius_at_distance(r, mu, t_next));
      vec3 rho_next = get_densities(u_atmosphere, r_next - u_atmosphere.bottom_radius);
      column = get_view_march_column(column, i, samples_per_segment, t - t_prev, rho_prev2,
                                     rho_prev, rho, rho_next);
      float mu_s_t = cosine_at_distance(r, mu_s, nu, t, r_t);
      vec2 sun_uv;
      float sun_fraction;
      vec3 sun_column;
      get_sun_visibility(u_atmosphere, r_t, mu_s_t, u_shadow_march, u_shadow_samples, sun_uv,
                         sun_fraction, sun_column);
      bool lit = is_sunlight_smooth(u_atmosphere, r_t, mu_s_t);
      if (sun_fraction > 0.0f) {
        vec3 g_rgb = vec3(0.0f);
        for (int band = 0; band < ATMOSPHERE_BANDS; ++band) {
          vec4 sun_optical_depth = get_sun_optical_depth_of_band(
              u_bands[band], u_transmittance, band, u_shadow_march, sun_uv, sun_column);
          vec4 g = get_single_scattering_integrand(u_bands[band], column, rho, sun_optical_depth,
                                                   sun_fraction, rayleigh_phase, mie_phase);
          g_rgb += vec3(dot(u_weight_r[band], g), dot(u_weight_g[band], g),
                        dot(u_weight_b[band], g));
        }
        accumulate_view_march_node(vec4(g_rgb, 0.0f), i, simpson, t - t_prev, t_next - t, lit,
                                   pair_lit, sum, pending);
      } else if (simpson && i % 2 == 0) {
        // In the planet's shadow no band receives sunlight: g = 0, and the pair
        // that ends here was not lit throughout, so its correction is dropped.
        pending = vec4(0.0f);
      }
      pair_lit = i % 2 == 0 ? lit : pair_lit && lit;
      rho_prev2 = rho_prev;
      rho_prev = rho;
      rho = rho_next;
      r_t = r_next;
      t_prev = t;
      t = t_next;
    }
    // The ground (one sun lookup per band at the ground point) and the sun disk,
    // both attenuated by the march's transmittance along the whole ray.
    bool ground = u_ground && meets_ground;
    bool sun_disk = u_sun_disk && !meets_ground && nu >= cos(u_atmosphere.sun_angular_radius);
    float mu_s_ground = cosine_at_distance(r, mu_s, nu, distance, u_atmosphere.bottom_radius);
    vec2 ground_uv = vec2(0.0f);
    float ground_fraction = 0.0f;
    if (ground) {
      ground_fraction = get_sun_visible_fraction(u_atmosphere, u_atmosphere.bottom_radius,
                                                 mu_s_ground);
      ground_uv = get_transmittance_texture_uv_from_r_mu(u_atmosphere,
                                                         u_atmosphere.bottom_radius, mu_s_ground);
    }
    rgb = sum.rgb;
    if (ground || sun_disk) {
      for (int band = 0; band < ATMOSPHERE_BANDS; ++band) {
        vec4 view_transmittance = exp(-get_extinction(u_bands[band], column));
        vec4 l = vec4(0.0f);
        if (ground) {
          vec4 sun = get_sun_transmittance_of_band(u_bands[band], u_transmittance, band, false,
                                                   ground_uv, ground_fraction, vec3(0.0f));
          l += get_ground_radiance(u_bands[band], sun, mu_s_ground, view_transmittance);
        }
        if (sun_disk) l += get_sun_disk_radiance(u_atmosphere, u_bands[band], view_transmittance);
        rgb += vec3(dot(u_weight_r[band], l), dot(u_weight_g[band], l), dot(u_weight_b[band], l));
      }
    }
  }
  if (u_output == 1) {
    vec3 mapped = vec3(1.0f) - exp(-u_exposure * max(rgb, vec3(0.0f)));
    frag_colour = vec4(srgb_encode(mapped.r), srgb_encode(mapped.g), srgb_encode(mapped.b), 1.0f);
  } else {
    frag_colour = vec4(rgb, 1.0f);
  }
}
