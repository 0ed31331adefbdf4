#version 330 core
// A full-screen triangle from gl_VertexID alone (no vertex buffers): the three
// vertices (-1,-1), (3,-1), (-1,3) cover the clip square [-1,1]^2 once, so
// every fragment of the viewport is shaded exactly once, with no diagonal seam.
// It lies on the far plane (ViewParameters::far_depth), so that with the depth
// test on it is drawn only where the caller's depth buffer holds no geometry.
// For a camera whose unnormalised view direction is affine in the image
// (camera.glsl's is_view_direction_affine), the vertices carry it, and the
// rasteriser's interpolation gives every pixel its own exactly: the fragment
// shaders only normalise it (on llvmpipe a third of the sky-view pass's cost).
#include "camera.glsl"

out vec3 v_direction;

void main() {
  vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0f - 1.0f;
  gl_Position = vec4(ndc, u_view.far_depth, 1.0f);
  vec2 pixel = vec2(0.5f * (ndc.x + 1.0f) * u_view.image.x, 0.5f * (1.0f - ndc.y) * u_view.image.y);
  v_direction = is_view_direction_affine(ATMOSPHERE_CAMERA_MODEL) ? get_affine_view_direction(pixel)
                                                                  : vec3(0.0f);
}
