#version 330 core
// Builds the sky-view table (sky_view.glsl) for the camera altitude and the
// sun's zenith cosine of the view block (its camera on the +z axis, the sun in
// the x-z plane, no sun disk): each texel is what its view ray sees
// (view_ray.glsl's get_sky_radiance, the sky pass's own march).
#include "sky_view.glsl"
#include "view_ray.glsl"

out vec4 radiance;

void main() {
  float mu;
  float phi;
  get_sky_view_ray_of_texel(u_view.sky_view_frame.x, gl_FragCoord.xy, u_view.sky_view_width,
                            u_view.sky_view_height, mu, phi);
  float sin_theta = safe_sqrt(1.0f - mu * mu);
  vec3 direction = vec3(sin_theta * cos(phi), sin_theta * sin(phi), mu);
  ViewRay ray;
  get_camera_view_ray(direction, ray);
  radiance = vec4(get_sky_radiance(u_transmittance, u_multiple_scattering, ray), 1.0f);
}
