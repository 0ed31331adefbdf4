#version 330 core
// Marches the RGB colour fit's training rays (atmosphere/src/sky_colour_fit.h),
// one per texel: what each ray sees (view_ray.glsl's get_sky_radiance, the
// sky pass's own march) for the atmosphere block's bands summed through its
// colour weights, which the fit sets to give either the radiance at its three
// wavelengths or the full spectrum's XYZ (gl/passes/colour_fit_pass.h).
#include "view_ray.glsl"

// Per texel, layer 0: the unit view direction (xyz) and the camera's radius
// (w, m); layer 1: the unit direction toward the sun (xyz) and the camera's
// altitude (w, m), in the camera's frame (+z up).
uniform sampler2DArray u_training_rays;

out vec4 radiance;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 view = texelFetch(u_training_rays, ivec3(texel, 0), 0);
  vec4 sun = texelFetch(u_training_rays, ivec3(texel, 1), 0);
  ViewRay ray;
  get_view_ray(u_atmosphere.atmosphere, vec4(0.0f, 0.0f, view.w, sun.w), vec3(sun), vec3(view),
               ray);
  radiance = vec4(get_sky_radiance(u_transmittance, u_multiple_scattering, ray), 1.0f);
}
