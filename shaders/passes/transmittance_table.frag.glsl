#version 330 core
// Builds layers ATMOSPHERE_TABLE_FIRST_BAND .. + ATMOSPHERE_TABLE_OUTPUTS - 1
// of the transmittance table (transmittance.glsl), one per draw buffer: each
// texel's column densities once, with ATMOSPHERE_TABLE_SAMPLES intervals per
// part of its ray, then every band's optical depth (the CPU build's maths,
// transmittance_table.cpp). The fragment-shader path of
// gl/passes/transmittance_table_pass.h; transmittance_table.comp.glsl is the
// compute path.
#include "transmittance.glsl"
#include "uniforms.glsl"

layout(location = 0) out vec4 optical_depth[ATMOSPHERE_TABLE_OUTPUTS];

void main() {
  vec3 column = compute_transmittance_table_texel_column(
      u_atmosphere.atmosphere, gl_FragCoord.xy, ATMOSPHERE_TABLE_SAMPLES);
  for (int k = 0; k < ATMOSPHERE_TABLE_OUTPUTS; ++k) {
    optical_depth[k] = get_extinction(u_atmosphere.bands[ATMOSPHERE_TABLE_FIRST_BAND + k], column);
  }
}
