#version 430 core
// Builds every layer of the transmittance table (transmittance.glsl) in one
// dispatch, one invocation per texel: its column densities once, with
// ATMOSPHERE_TABLE_SAMPLES intervals per part of its ray, then each of the
// ATMOSPHERE_BANDS bands' optical depth, stored into its layer (the CPU
// build's maths, transmittance_table.cpp). The compute path of
// gl/passes/transmittance_table_pass.h; transmittance_table.frag.glsl is the
// fragment-shader path, for OpenGL 3.3.
#include "transmittance.glsl"
#include "uniforms.glsl"

layout(local_size_x = ATMOSPHERE_TABLE_GROUP_WIDTH,
       local_size_y = ATMOSPHERE_TABLE_GROUP_HEIGHT) in;
layout(rgba32f) writeonly uniform image2DArray u_table;

void main() {
  AtmosphereParameters atmosphere = u_atmosphere.atmosphere;
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (texel.x >= atmosphere.transmittance_width || texel.y >= atmosphere.transmittance_height) {
    return;
  }
  vec3 column = compute_transmittance_table_texel_column(atmosphere, vec2(texel) + 0.5f,
                                                         ATMOSPHERE_TABLE_SAMPLES);
  for (int k = 0; k < ATMOSPHERE_BANDS; ++k) {
    imageStore(u_table, ivec3(texel, k), get_extinction(u_atmosphere.bands[k], column));
  }
}
