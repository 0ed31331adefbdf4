// sky_view.glsl -- the sky-view table: the sky's radiance (linear sRGB,
// cd m^-2) seen from the camera's altitude in every direction, for the sun's
// current elevation, built when either changes (Hillaire 2020's idea, in a
// mapping of this file's own), so that the sky pass is one lookup per pixel
// plus the sun disk. Rules of the shared source: see geometry.glsl.
//
// The table is `width` x `height` texels (a 2D texture):
//  - Columns: phi, the azimuth of the view direction from the sun's, in [0,
//    pi] (the sky is symmetric about the sun's vertical plane), as u = sqrt(phi
//    / pi): texels crowd toward the sun, whose aureole (the aerosols' forward
//    peak) changes fastest.
//  - Rows: the upper half (rows 0 .. height / 2 - 1) is the sky above the
//    horizon, the lower half the ground and the air in front of it. With theta
//    the view's zenith angle and theta_h the horizon's (cos theta_h = -rho / r),
//    the sky's row coordinate is 1 - sqrt(1 - theta / theta_h) and the
//    ground's sqrt((theta - theta_h) / (pi - theta_h)): both crowd toward the
//    horizon, where the sky changes fastest (a zenith-to-horizon gradient, the
//    twilight band, the ground's edge). Each half maps its range onto its own
//    texel centres, so a lookup never blends sky with ground across the
//    horizon; which half a view ray uses is decided by ray_intersects_ground,
//    exactly as the march decides it.
// The sun disk is not in the table (it is a fraction of a degree): the sky pass
// adds it in closed form, from ViewParameters::sun_disk_c* (a log-quadratic in
// the view's zenith cosine across the disk, fitted on the CPU where the table is
// rebuilt: the disk's transmittance changes across it at sunset).
#ifndef ATMOSPHERE_SKY_VIEW_GLSL
#define ATMOSPHERE_SKY_VIEW_GLSL

#include "geometry.glsl"
#include "transmittance.glsl"

// The horizon's zenith angle seen from radius r (in the atmosphere).
float get_horizon_zenith_angle(IN(AtmosphereParameters) atmosphere, float r) {
  return acos(clamp_cosine(-get_horizon_distance(atmosphere, r) / r));
}

// The table coordinate (u, v in [0, 1]) of a view ray with zenith cosine mu
// and azimuth phi (rad, [0, pi]) from the sun's, for a horizon at zenith angle
// theta_h; `meets_ground` chooses the half.
vec2 get_sky_view_uv(float theta_h, float mu, float phi, bool meets_ground, int width, int height) {
  float theta = acos(clamp_cosine(mu));
  int half_rows = height / 2;
  float row;  // a texel-centre coordinate in [0, height)
  if (!meets_ground) {
    float x = 1.0f - safe_sqrt(1.0f - clamp(theta / theta_h, 0.0f, 1.0f));
    row = 0.5f + x * float(half_rows - 1);
  } else {
    float x = safe_sqrt(clamp((theta - theta_h) / (kPi - theta_h), 0.0f, 1.0f));
    row = float(half_rows) + 0.5f + x * float(height - half_rows - 1);
  }
  float u = get_texture_coord_from_unit_range(safe_sqrt(clamp(phi / kPi, 0.0f, 1.0f)), width);
  return vec2(u, row / float(height));
}

// The view ray of texel (i + 0.5, j + 0.5) = `frag_coord`: its zenith cosine
// and its azimuth from the sun's.
void get_sky_view_ray_of_texel(float theta_h, vec2 frag_coord, int width, int height, OUT(float) mu,
                               OUT(float) phi) {
  float x_u = get_unit_range_from_texture_coord(frag_coord.x / float(width), width);
  phi = kPi * x_u * x_u;
  int half_rows = height / 2;
  float j = frag_coord.y - 0.5f;
  float theta;
  if (j < float(half_rows)) {
    float x = j / float(max(half_rows - 1, 1));
    theta = theta_h * (1.0f - (1.0f - x) * (1.0f - x));
    // Keep the horizon row just above the horizon (in float the exact horizon
    // can round either way).
    theta = min(theta, theta_h - 1e-5f);
  } else {
    float x = (j - float(half_rows)) / float(max(height - half_rows - 1, 1));
    theta = theta_h + (kPi - theta_h) * x * x;
    theta = max(theta, theta_h + 1e-5f);
  }
  mu = cos(theta);
}

// The zenith cosines of the sun disk's lower and upper edges, for a sun at
// zenith cosine mu_s and angular radius alpha.
void get_sun_disk_range(float mu_s, float alpha, OUT(float) mu_low, OUT(float) mu_high) {
  float theta_s = acos(clamp_cosine(mu_s));
  mu_low = cos(min(theta_s + alpha, kPi));
  mu_high = cos(max(theta_s - alpha, 0.0f));
}

// The azimuth (rad, [0, pi]) of `direction` from the sun's, about the unit
// `zenith`: 0 when either is along the zenith.
float get_azimuth_from_sun(vec3 zenith, vec3 direction, vec3 sun) {
  vec3 d = direction - dot(direction, zenith) * zenith;
  vec3 s = sun - dot(sun, zenith) * zenith;
  float dd = dot(d, d);
  float ss = dot(s, s);
  if (dd < 1e-12f || ss < 1e-12f) return 0.0f;
  return acos(clamp_cosine(dot(d, s) / sqrt(dd * ss)));
}

#endif  // ATMOSPHERE_SKY_VIEW_GLSL
