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
      float alpha = u_atmosphere.sun_angular_radius;
      for (int k = 0; k < ATMOSPHERE_BANDS; ++k) {
        vec4 l = u_bands[k].solar_irradiance / (kPi * alpha * alpha);
        rgb += vec3(dot(u_weight_r[k], l), dot(u_weight_g[k], l), dot(u_weight_b[k], l));
      }
    }
  } else {
    bool meets_ground = ray_intersects_ground(u_atmosphere, r, mu);
    float distance = distance_to_nearest_atmosphere_boundary(u_atmosphere, r, mu, meets_ground);
    // The view ray is integrated in segments, each by the shared (uniform
    // trapezoid) single-scattering march from its own start, attenuated by the
    // transmittance from the camera to that start. The segments crowd around the
    // ray's lowest point (its perigee, t_p = -r mu, clamped to the ray), where
    // every density profile peaks: the ray is split there, and each part of
    // length l gets boundaries at t_p +- l (k / K)^2, like the table's quadrature.
    // A uniform march would need ~8x the samples for the same error on a zenith
    // ray from the ground through the 1.2 km aerosol layer (trapezoid error
    // h^2 / (12 H^2) per scale height H).
    int segments = min(kViewSegments, u_view_samples);
    int samples_per_segment = max(u_view_samples / segments, 1);
    float t_p = clamp(-r * mu, 0.0f, distance);
    for (int part = 0; part < 2; ++part) {
      float part_length = part == 0 ? distance - t_p : t_p;
      if (part_length <= 0.0f) continue;
      float direction = part == 0 ? 1.0f : -1.0f;
      // Both parts present: half the segments each.
      int part_segments = (t_p > 0.0f && t_p < distance) ? max(segments / 2, 1) : segments;
      for (int k = 0; k < part_segments; ++k) {
        float s0 = float(k) / float(part_segments);
        float s1 = float(k + 1) / float(part_segments);
        float a = t_p + direction * part_length * s0 * s0;
        float b = t_p + direction * part_length * s1 * s1;
        float t0 = min(a, b);
        float length = abs(b - a);
        float r0 = clamp_radius(u_atmosphere, radius_at_distance(r, mu, t0));
        float mu0 = cosine_at_distance(r, mu, 1.0f, t0, r0);
        float mu_s0 = cosine_at_distance(r, mu_s, nu, t0, r0);
        for (int band = 0; band < ATMOSPHERE_BANDS; ++band) {
          vec4 rayleigh;
          vec4 mie;
          compute_single_scattering(u_atmosphere, u_bands[band], u_transmittance, band, r0, mu0,
                                    mu_s0, nu, length, samples_per_segment, u_shadow_march,
                                    u_shadow_samples, rayleigh, mie);
          vec4 l = (rayleigh + mie) * get_transmittance(u_atmosphere, u_transmittance, band, r,
                                                        mu, t0, meets_ground);
          rgb += vec3(dot(u_weight_r[band], l), dot(u_weight_g[band], l),
                      dot(u_weight_b[band], l));
        }
      }
    }
    for (int band = 0; band < ATMOSPHERE_BANDS; ++band) {
      vec4 l = vec4(0.0f);
      if (u_ground) {
        l += compute_ground_radiance(u_atmosphere, u_bands[band], u_transmittance, band, r, mu,
                                     mu_s, nu);
      }
      if (u_sun_disk) {
        l += compute_sun_disk_radiance(u_atmosphere, u_bands[band], u_transmittance, band, r, mu,
                                       nu);
      }
      rgb += vec3(dot(u_weight_r[band], l), dot(u_weight_g[band], l), dot(u_weight_b[band], l));
    }
  }
  if (u_output == 1) {
    vec3 mapped = vec3(1.0f) - exp(-u_exposure * max(rgb, vec3(0.0f)));
    frag_colour = vec4(srgb_encode(mapped.r), srgb_encode(mapped.g), srgb_encode(mapped.b), 1.0f);
  } else {
    frag_colour = vec4(rgb, 1.0f);
  }
}
