#version 330 core
// The composite pass: the aerial perspective (and fog) between the camera and
// every scene point of the caller's depth (or distance) texture, applied to the
// caller's colour by dual-source blending, dst = inscatter + transmittance * dst
// (glBlendFuncSeparate(GL_ONE, GL_SRC1_COLOR, GL_ZERO, GL_ONE): the colour in one
// pass, the destination's alpha kept). Pixels at the far plane are left to the
// sky pass.
#include "camera.glsl"
#include "view_ray.glsl"

uniform sampler2D u_scene_depth;

layout(location = 0, index = 0) out vec4 inscatter;
layout(location = 0, index = 1) out vec4 transmittance;

void main() {
  float value = texelFetch(u_scene_depth, ivec2(gl_FragCoord.xy), 0).r;
  vec2 pixel = get_image_position(gl_FragCoord.xy);
  vec3 direction;
  if (is_scene_sky(value) || !get_view_direction(pixel, direction)) discard;
  ViewRay ray;
  get_camera_view_ray(direction, ray);
  vec3 s;
  vec3 t;
  get_aerial_perspective(u_transmittance, ray, get_scene_distance(pixel, value),
                         dot(direction, vec3(u_view.forward)), s, t);
  inscatter = vec4(s, 0.0f);
  transmittance = vec4(t, 1.0f);
}
