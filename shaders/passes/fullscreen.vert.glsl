#version 330 core
// A full-screen triangle from gl_VertexID alone (no vertex buffers): the three
// vertices (-1,-1), (3,-1), (-1,3) cover the clip square [-1,1]^2 once, so
// every fragment of the viewport is shaded exactly once, with no diagonal seam.
// It lies on the far plane (ViewParameters::far_depth), so that with the depth
// test on it is drawn only where the caller's depth buffer holds no geometry.
#include "uniforms.glsl"

void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, u_view.far_depth, 1.0);
}
