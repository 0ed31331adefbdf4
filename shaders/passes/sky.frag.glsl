#version 330 core
// The sky pass: what each pixel's view ray sees of the sky (view_ray.glsl's
// get_sky_radiance), in linear sRGB or tone-mapped for an 8-bit target.
#include "camera.glsl"
#include "view_ray.glsl"

out vec4 frag_colour;

void main() {
  vec2 pixel = get_image_position(gl_FragCoord.xy);
  vec3 direction;
  if (!get_view_direction(pixel, direction)) {
    frag_colour = vec4(0.0f);  // outside a fisheye's circle: alpha 0
    return;
  }
  if (u_view.output_mode == kOutputViewDirection) {
    frag_colour = vec4(direction, 1.0f);
    return;
  }
  ViewRay ray;
  get_camera_view_ray(direction, ray);
  frag_colour = get_output_colour(get_sky_radiance(u_transmittance, ray));
}
