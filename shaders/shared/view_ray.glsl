// view_ray.glsl -- what one view ray sees: the sky (sky pass) and the aerial
// perspective in front of a scene point (composite pass), for every band, as
// the passes run them and as the CPU runs them.
// Rules of the shared source: see geometry.glsl; the uniform blocks: see
// ATMOSPHERE_UNIFORMS_PARAMS in params.glsl.
#ifndef ATMOSPHERE_VIEW_RAY_GLSL
#define ATMOSPHERE_VIEW_RAY_GLSL

#include "colour.glsl"
#include "fog.glsl"
#include "march.glsl"

// Whether the composite marches the atmosphere: as ATMOSPHERE_FOG_MEDIUM
// (march.glsl), a constant the GPU pass is compiled with, and on the CPU the
// view's flag.
#ifdef ATMOSPHERE_CPP
#define ATMOSPHERE_AERIAL_PERSPECTIVE (u_view.aerial_perspective != 0)
#endif

// The ray from a camera at `camera` (xyz: relative to the planet's centre, m; w:
// its exact altitude) along the unit `direction`, the sun toward the unit
// `sun`, all in one frame.
void get_view_ray(IN(AtmosphereParameters) atmosphere, vec4 camera, vec3 sun, vec3 direction,
                  OUT(ViewRay) ray) {
  vec3 position = vec3(camera);
  float r0 = length(position);
  vec3 zenith = position / max(r0, 1e-30f);
  float r = r0;
  float mu = clamp_cosine(dot(zenith, direction));
  ray.nu = clamp_cosine(dot(direction, sun));
  ray.mu_s = clamp_cosine(dot(zenith, sun));
  ray.h = camera.w;
  float offset;
  ray.in_atmosphere = move_to_top_atmosphere_boundary(atmosphere, r, mu, offset);
  if (offset > 0.0f) {
    ray.mu_s = cosine_at_distance(r0, ray.mu_s, ray.nu, offset, r);
    ray.h = atmosphere.top_radius - atmosphere.bottom_radius;
  }
  ray.r = clamp_radius(atmosphere, r);
  ray.mu = mu;
  ray.offset = offset;
}

// The ray from the view's camera along the unit `direction`.
void get_camera_view_ray(ATMOSPHERE_UNIFORMS_PARAMS vec3 direction, OUT(ViewRay) ray) {
  get_view_ray(u_atmosphere.atmosphere, u_view.camera, vec3(u_view.sun_direction), direction, ray);
}

// The fog's column density (m) along the view ray from radius r, altitude h,
// zenith cosine mu over its first `length` metres, `offset` m from the camera:
// as the march counts it (from the fog's start distance, clamped at its cutoff).
float get_view_ray_fog_column(IN(FogParameters) fog, float r, float h, float mu, float offset,
                              float length) {
  float fog_start = clamp(fog.start_distance - offset, 0.0f, length);
  float fog_r = radius_at_distance(r, mu, fog_start);
  float fog_h = max(altitude_at_distance(h, r, mu, fog_start), 0.0f);
  float fog_mu = cosine_at_distance(r, mu, 1.0f, fog_start, fog_r);
  return get_view_march_fog_column(fog, fog_start, fog_r, fog_h, fog_mu, length);
}

// The sun disk's radiance along `ray` (linear sRGB, cd m^-2) where the ray is
// within the disk and meets no ground: E_sun over the disk's solid angle,
// through the atmosphere (the table) and the fog.
vec3 get_sun_disk_radiance_rgb(ATMOSPHERE_UNIFORMS_PARAMS IN(sampler2DArray) transmittance_texture,
                               IN(ViewRay) ray) {
  if (ray_intersects_ground(u_atmosphere.atmosphere, ray.r, ray.mu)) return vec3(0.0f);
  float fog_column = 0.0f;
  if (ATMOSPHERE_FOG_MEDIUM) {
    fog_column = get_view_ray_fog_column(
        u_atmosphere.fog, ray.r, ray.h, ray.mu, ray.offset,
        distance_to_top_atmosphere_boundary(u_atmosphere.atmosphere, ray.r, ray.mu));
  }
  vec3 rgb = vec3(0.0f);
  for (int k = 0; k < ATMOSPHERE_BAND_COUNT; ++k) {
    vec4 t = get_transmittance_to_top_atmosphere_boundary(u_atmosphere.atmosphere,
                                                          transmittance_texture, k, ray.r, ray.mu) *
             exp(-u_atmosphere.bands[k].fog_extinction * fog_column);
    rgb += get_band_radiance_rgb(
        u_atmosphere.colours[k],
        get_sun_disk_radiance(u_atmosphere.atmosphere, u_atmosphere.bands[k], t));
  }
  return rgb;
}

// The sky along `ray`: single scattering by the atmosphere and the fog medium
// (and, with ATMOSPHERE_MULTIPLE_SCATTERING, the light scattered more than
// once, and the sky's light on the ground), the ground and the sun disk (as the
// view asks for them), both seen through the atmosphere and the fog; linear
// sRGB, cd m^-2.
vec3 get_sky_radiance(ATMOSPHERE_UNIFORMS_PARAMS IN(sampler2DArray) transmittance_texture,
    IN(sampler2DArray) multiple_scattering_texture,
                      IN(ViewRay) ray) {
  bool sun_disk = u_view.sun_disk != 0 && ray.nu >= cos(u_atmosphere.atmosphere.sun_angular_radius);
  vec3 rgb = vec3(0.0f);
  if (!ray.in_atmosphere) {
    // Empty space: only the unattenuated sun disk.
    if (sun_disk) {
      for (int k = 0; k < ATMOSPHERE_BAND_COUNT; ++k) {
        rgb += get_band_radiance_rgb(
            u_atmosphere.colours[k],
            get_sun_disk_radiance(u_atmosphere.atmosphere, u_atmosphere.bands[k], vec4(1.0f)));
      }
    }
    return rgb;
  }
  bool meets_ground = ray_intersects_ground(u_atmosphere.atmosphere, ray.r, ray.mu);
  float distance =
      distance_to_nearest_atmosphere_boundary(u_atmosphere.atmosphere, ray.r, ray.mu, meets_ground);
  ViewMarchColumns columns;
  rgb = march_view_ray(ATMOSPHERE_UNIFORMS_ARGS transmittance_texture, multiple_scattering_texture, ray, distance, columns);
  // The ground (one sun lookup per band at the ground point) and the sun disk,
  // both attenuated by the march's transmittance along the whole ray.
  bool ground = u_view.ground != 0 && meets_ground;
  sun_disk = sun_disk && !meets_ground;
  if (!ground && !sun_disk) return rgb;
  float bottom = u_atmosphere.atmosphere.bottom_radius;
  float mu_s_ground = cosine_at_distance(ray.r, ray.mu_s, ray.nu, distance, bottom);
  // The ground keeps the sun's disk setting smoothly (its visible fraction): a
  // Lambertian ground's light, E cos(theta_s), is already near 0 where the disk
  // crosses its horizon, so this differs from the reference's point sun by
  // E T sin(alpha) at most there.
  float ground_fraction = get_sun_visible_fraction(u_atmosphere.atmosphere, bottom, mu_s_ground);
  vec2 ground_uv =
      get_transmittance_texture_uv_from_r_mu(u_atmosphere.atmosphere, bottom, mu_s_ground);
  vec2 sky_irradiance_uv = get_sky_irradiance_uv(u_atmosphere.atmosphere, mu_s_ground);
  float fog_sun_column = 0.0f;
  if (ground && ATMOSPHERE_FOG_MEDIUM && ground_fraction > 0.0f) {
    fog_sun_column = get_fog_column(
        u_atmosphere.fog.profile, bottom, 0.0f, mu_s_ground,
        distance_to_top_atmosphere_boundary(u_atmosphere.atmosphere, bottom, mu_s_ground));
  }
  for (int k = 0; k < ATMOSPHERE_BAND_COUNT; ++k) {
    vec4 view_transmittance = get_view_march_transmittance(u_atmosphere.bands[k], columns);
    vec4 l = vec4(0.0f);
    if (ground) {
      vec4 sun = get_ground_sun_transmittance(u_atmosphere.bands[k], transmittance_texture, k,
                                              ground_uv, ground_fraction, fog_sun_column);
      l += get_ground_radiance(u_atmosphere.bands[k], sun, mu_s_ground, view_transmittance);
      if (ATMOSPHERE_MULTIPLE_SCATTERING) {
        // The sky's light on the ground too (its irradiance from the table).
        l += u_atmosphere.bands[k].ground_albedo * (1.0f / kPi) *
             get_multiple_scattering(multiple_scattering_texture, k, sky_irradiance_uv) *
             view_transmittance;
      }
    }
    if (sun_disk) {
      l +=
          get_sun_disk_radiance(u_atmosphere.atmosphere, u_atmosphere.bands[k], view_transmittance);
    }
    rgb += get_band_radiance_rgb(u_atmosphere.colours[k], l);
  }
  return rgb;
}

// The distance (m) from the camera along `ray` where it meets the ground or
// leaves the atmosphere (0 for a ray that misses it): no scene point's aerial
// perspective reaches beyond.
float get_view_ray_end(ATMOSPHERE_UNIFORMS_PARAMS IN(ViewRay) ray) {
  bool meets_ground = ray_intersects_ground(u_atmosphere.atmosphere, ray.r, ray.mu);
  float length =
      distance_to_nearest_atmosphere_boundary(u_atmosphere.atmosphere, ray.r, ray.mu, meets_ground);
  return ray.in_atmosphere ? ray.offset + length : 0.0f;
}

// The atmosphere (and fog medium) along the first `segment_length` metres of
// `ray` (in the atmosphere): a scene point's colour C behind it becomes
// transmittance * C + inscatter (linear sRGB, cd m^-2).
void march_aerial_segment(ATMOSPHERE_UNIFORMS_PARAMS IN(sampler2DArray) transmittance_texture,
    IN(sampler2DArray) multiple_scattering_texture,
                          IN(ViewRay) ray, float segment_length, OUT(vec3) inscatter,
                          OUT(vec3) transmittance) {
  ViewMarchColumns columns;
  inscatter =
      march_view_ray(ATMOSPHERE_UNIFORMS_ARGS transmittance_texture, multiple_scattering_texture, ray, segment_length, columns);
  transmittance = vec3(0.0f);
  for (int k = 0; k < ATMOSPHERE_BAND_COUNT; ++k) {
    transmittance += get_band_transmittance_rgb(
        u_atmosphere.colours[k], get_view_march_transmittance(u_atmosphere.bands[k], columns));
  }
  transmittance = max(transmittance, vec3(0.0f));
}

// The aerial perspective's atmosphere (and fog medium) between the camera and
// a scene point at `distance` (m) from it along `ray`. The segment ends where
// the ray meets the ground or leaves the atmosphere, if that is nearer.
void march_aerial_perspective(ATMOSPHERE_UNIFORMS_PARAMS IN(sampler2DArray) transmittance_texture,
    IN(sampler2DArray) multiple_scattering_texture,
                              IN(ViewRay) ray, float distance, OUT(vec3) inscatter,
                              OUT(vec3) transmittance) {
  inscatter = vec3(0.0f);
  transmittance = vec3(1.0f);
  float end = get_view_ray_end(ATMOSPHERE_UNIFORMS_ARGS ray);
  if (ray.in_atmosphere && distance > ray.offset) {
    march_aerial_segment(ATMOSPHERE_UNIFORMS_ARGS transmittance_texture, multiple_scattering_texture, ray,
                         min(distance, end) - ray.offset, inscatter, transmittance);
  }
}

// The GL fog modes applied to a composite's T and S, as the fixed-function
// stage does, last: f (T C + S) + (1 - f) C_fog, for a scene point at
// `distance` (m) along a view ray of cosine `forward_cosine` to the camera's
// forward axis.
void apply_gl_fog(ATMOSPHERE_UNIFORMS_PARAMS float distance, float forward_cosine,
                  INOUT(vec3) inscatter, INOUT(vec3) transmittance) {
  FogParameters fog = u_atmosphere.fog;
  float f = get_gl_fog_factor(fog, get_gl_fog_distance(fog, distance, forward_cosine));
  inscatter = f * inscatter + (1.0f - f) * vec3(fog.colour);
  transmittance = f * transmittance;
}

// The aerial perspective in front of a scene point at `distance` (m) from the
// camera along `ray`, whose direction makes cosine `forward_cosine` with the
// camera's forward axis (for the eye-plane fog distance): the atmosphere and
// the fog medium together (march_aerial_perspective), then the GL fog modes
// (apply_gl_fog). Without ATMOSPHERE_AERIAL_PERSPECTIVE, T = 1 and S = 0 before
// the GL fog.
void get_aerial_perspective(ATMOSPHERE_UNIFORMS_PARAMS IN(sampler2DArray) transmittance_texture,
    IN(sampler2DArray) multiple_scattering_texture,
                            IN(ViewRay) ray, float distance, float forward_cosine,
                            OUT(vec3) inscatter, OUT(vec3) transmittance) {
  inscatter = vec3(0.0f);
  transmittance = vec3(1.0f);
  if (ATMOSPHERE_AERIAL_PERSPECTIVE) {
    march_aerial_perspective(ATMOSPHERE_UNIFORMS_ARGS transmittance_texture, multiple_scattering_texture, ray, distance,
                             inscatter, transmittance);
  }
  apply_gl_fog(ATMOSPHERE_UNIFORMS_ARGS distance, forward_cosine, inscatter, transmittance);
}

#endif  // ATMOSPHERE_VIEW_RAY_GLSL
