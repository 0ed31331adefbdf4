#version 330 core
// The table builds' full-screen triangle (transmittance_table.frag.glsl): the
// vertices (-1,-1), (3,-1), (-1,3) from gl_VertexID alone, no uniforms, so that
// every texel of the viewport (the table) is shaded exactly once, at its centre
// gl_FragCoord.xy = (i + 0.5, j + 0.5).
void main() {
  vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0f - 1.0f;
  gl_Position = vec4(ndc, 0.0f, 1.0f);
}
