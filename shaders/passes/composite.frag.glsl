#version 330 core
// The composite pass: the aerial perspective (and fog) between the camera and
// every scene point of the caller's depth (or distance) texture, applied to the
// caller's colour by dual-source blending, dst = inscatter + transmittance * dst
// (glBlendFuncSeparate(GL_ONE, GL_SRC1_COLOR, GL_ZERO, GL_ONE): the colour in one
// pass, the destination's alpha kept). Pixels at the far plane are left to the
// sky pass.
#include "aerial_volume.glsl"
#include "camera.glsl"
#include "view_ray.glsl"

uniform sampler2D u_scene_depth;
uniform sampler3D u_aerial_inscatter;  // the volume (ATMOSPHERE_AERIAL_VOLUME)
uniform sampler3D u_aerial_transmittance;
in vec3 v_direction;  // fullscreen.vert.glsl

layout(location = 0, index = 0) out vec4 inscatter;
layout(location = 0, index = 1) out vec4 transmittance;

void main() {
  float value = texelFetch(u_scene_depth, ivec2(gl_FragCoord.xy), 0).r;
  vec2 pixel = get_image_position(gl_FragCoord.xy);
  vec3 direction = normalize(v_direction);
  if (is_scene_sky(value) || (!is_view_direction_affine(ATMOSPHERE_CAMERA_MODEL) &&
                              !get_view_direction(pixel, direction))) {
    discard;
  }
  float distance = get_scene_distance(pixel, value);
  vec3 s = vec3(0.0f);
  vec3 t = vec3(1.0f);
  if (ATMOSPHERE_AERIAL_VOLUME) {
    // Trilinear, between the slices about the point's distance; nearer than
    // the first slice, its values scaled by the fraction of its distance.
    vec2 uv = (gl_FragCoord.xy - vec2(u_view.viewport.x, u_view.viewport.y)) /
              vec2(u_view.viewport.z, u_view.viewport.w);
    // The volume's texels stand for rays a little off this pixel's: where they
    // meet the ground or leave the atmosphere differs, so the lookup stops
    // where this pixel's own ray does.
    ViewRay ray;
    get_camera_view_ray(direction, ray);
    float slice;
    float near;
    get_aerial_volume_lookup(u_view.aerial_volume, min(distance, get_view_ray_end(ray)), slice,
                             near);
    vec3 at = vec3(uv, slice);
    s = vec3(texture(u_aerial_inscatter, at)) * near;
    t = vec3(1.0f) - (vec3(1.0f) - vec3(texture(u_aerial_transmittance, at))) * near;
  } else if (ATMOSPHERE_AERIAL_PERSPECTIVE) {
    ViewRay ray;
    get_camera_view_ray(direction, ray);
    march_aerial_perspective(u_transmittance, u_multiple_scattering, ray, distance, s, t);
  }
  apply_gl_fog(distance, dot(direction, vec3(u_view.forward)), s, t);
  inscatter = vec4(s, 0.0f);
  transmittance = vec4(t, 1.0f);
}
