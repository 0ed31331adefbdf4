#version 330 core
// The sky pass: what each pixel's view ray sees of the sky, in linear sRGB or
// tone-mapped for an 8-bit target. With ATMOSPHERE_SKY_VIEW_TABLE (the pass's
// compile-time choice; the camera is then in the atmosphere), a lookup in the
// sky-view table (sky_view.glsl) plus the sun disk in closed form; otherwise
// the march (view_ray.glsl's get_sky_radiance).
#include "camera.glsl"
#include "sky_view.glsl"
#include "view_ray.glsl"

in vec3 v_direction;  // fullscreen.vert.glsl
out vec4 frag_colour;

void main() {
  vec2 pixel = get_image_position(gl_FragCoord.xy);
  vec3 direction = normalize(v_direction);
  if (!is_view_direction_affine(ATMOSPHERE_CAMERA_MODEL) && !get_view_direction(pixel, direction)) {
    frag_colour = vec4(0.0f);  // outside a fisheye's circle: alpha 0
    return;
  }
  if (ATMOSPHERE_OUTPUT_MODE == kOutputViewDirection) {
    frag_colour = vec4(direction, 1.0f);
    return;
  }
  vec3 rgb;
  if (ATMOSPHERE_SKY_VIEW_TABLE) {
    // Only the view's zenith cosine and its azimuth from the sun change from
    // pixel to pixel.
    AtmosphereParameters atmosphere = u_atmosphere.atmosphere;
    vec3 zenith = normalize(vec3(u_view.camera));
    vec3 sun = vec3(u_view.sun_direction);
    float r = clamp_radius(atmosphere, atmosphere.bottom_radius + u_view.camera.w);
    float mu = clamp_cosine(dot(zenith, direction));
    bool meets_ground = ray_intersects_ground(atmosphere, r, mu);
    vec2 uv =
        get_sky_view_uv(u_view.sky_view_frame.x, mu, get_azimuth_from_sun(zenith, direction, sun),
                        meets_ground, u_view.sky_view_width, u_view.sky_view_height);
    rgb = vec3(texture(u_sky_view, uv));
    // The disk in closed form, without a branch (llvmpipe runs both sides of one,
    // and this one made the whole pass 1.8x slower, measured with bench_sky_pass).
    bool in_disk = u_view.sun_disk != 0 && !meets_ground &&
                   dot(direction, sun) >= cos(atmosphere.sun_angular_radius);
    float x = clamp(2.0f * (mu - u_view.sky_view_frame.y) /
                            max(u_view.sky_view_frame.z - u_view.sky_view_frame.y, 1e-30f) -
                        1.0f,
                    -1.0f, 1.0f);
    rgb += exp(vec3(u_view.sun_disk_c0) +
               x * (vec3(u_view.sun_disk_c1) + x * vec3(u_view.sun_disk_c2))) *
           (in_disk ? 1.0f : 0.0f);
  } else {
    ViewRay ray;
    get_camera_view_ray(direction, ray);
    rgb = get_sky_radiance(u_transmittance, u_multiple_scattering, ray);
  }
  frag_colour = get_output_colour(rgb);
}
