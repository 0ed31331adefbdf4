#version 330 core
// Builds one slice (ViewParameters::aerial_volume_slice) of the aerial-perspective
// volume (aerial_volume.glsl): each texel is the atmosphere and fog medium
// between the camera and the point at the slice's distance along the texel's
// view ray (view_ray.glsl's march_aerial_perspective, the composite's own
// march), into two attachments, the slice of the in-scattering volume and of
// the transmittance volume. The GL fog modes are left to the composite, which
// knows each pixel's own distance.
#include "aerial_volume.glsl"
#include "camera.glsl"
#include "view_ray.glsl"

in vec3 v_direction;  // fullscreen.vert.glsl

layout(location = 0) out vec4 inscatter;
layout(location = 1) out vec4 transmittance;

void main() {
  vec2 pixel = get_image_position(gl_FragCoord.xy);
  vec3 direction = normalize(v_direction);
  inscatter = vec4(0.0f);
  transmittance = vec4(1.0f);
  if (!is_view_direction_affine(ATMOSPHERE_CAMERA_MODEL) && !get_view_direction(pixel, direction)) {
    // A texel outside a fisheye's circle takes the ray of the circle's edge
    // in its direction: the pixels at the rim interpolate toward their own
    // horizon, not toward empty texels (which made them up to 20 % too dark).
    vec2 centre = 0.5f * u_view.image.xy;
    vec2 offset = pixel - centre;
    float radius = 0.5f * min(u_view.image.x, u_view.image.y);
    if (!get_view_direction(centre + offset * (radius * 0.9999f / length(offset)), direction)) {
      return;
    }
  }
  ViewRay ray;
  get_camera_view_ray(direction, ray);
  float distance =
      get_aerial_volume_slice_distance(u_view.aerial_volume, u_view.aerial_volume_slice);
  // Through the ground, as if the planet were air at ground level (the march
  // clamps its nodes' altitudes at 0) to where the ray leaves the atmosphere:
  // so that the texels vary smoothly with the direction, and a pixel whose own
  // ray meets the ground reads, at its ground point's distance, what its
  // neighbours' rays would have seen there (composite.frag.glsl stops its
  // lookups at that distance).
  if (ray.in_atmosphere && distance > ray.offset) {
    float length = distance_to_top_atmosphere_boundary(u_atmosphere.atmosphere, ray.r, ray.mu);
    vec3 s;
    vec3 t;
    march_aerial_segment(u_transmittance, u_multiple_scattering, ray, min(distance - ray.offset, length), s, t);
    inscatter = vec4(s, 1.0f);
    transmittance = vec4(t, 1.0f);
  }
}
