#version 330 core
// Builds layers ATMOSPHERE_TABLE_FIRST_BAND .. + ATMOSPHERE_TABLE_OUTPUTS - 1
// of the multiple-scattering table (multiple_scattering.glsl), one per draw
// buffer: each texel's Psi_ms with ATMOSPHERE_MS_ZENITH_DIRECTIONS x
// ATMOSPHERE_MS_AZIMUTH_DIRECTIONS directions of ATMOSPHERE_MS_SAMPLES nodes
// each, the sunlight from the transmittance table (the CPU build's maths,
// multiple_scattering_table.cpp); the top row, the ground's sky irradiance.
// ATMOSPHERE_MS_ITERATE: an iteration, reading the table before it
// (u_multiple_scattering).
#include "multiple_scattering.glsl"
#include "uniforms.glsl"

// Outputs [0, n): ln Psi_ms of the draw's bands; [n, 2 n): its anisotropy.
layout(location = 0) out vec4 psi[2 * ATMOSPHERE_TABLE_OUTPUTS];

void main() {
  AtmosphereParameters atmosphere = u_atmosphere.atmosphere;
  float h;
  float mu_s;
  get_multiple_scattering_texel_h_mu_s(atmosphere, gl_FragCoord.xy, h, mu_s);
  bool irradiance = is_sky_irradiance_texel(atmosphere, gl_FragCoord.xy);
  for (int k = 0; k < ATMOSPHERE_TABLE_OUTPUTS; ++k) {
    int layer = ATMOSPHERE_TABLE_FIRST_BAND + k;
    vec4 multiple;
    vec4 anisotropy;
    vec4 sky_irradiance;
    compute_multiple_scattering(atmosphere, u_atmosphere.fog, u_atmosphere.bands[layer],
                                u_transmittance, u_multiple_scattering, ATMOSPHERE_MS_ITERATE,
                                layer, h, mu_s, ATMOSPHERE_MS_ZENITH_DIRECTIONS,
                                ATMOSPHERE_MS_AZIMUTH_DIRECTIONS, ATMOSPHERE_MS_SAMPLES,
                                ATMOSPHERE_FOG_MEDIUM, multiple, anisotropy, sky_irradiance);
    psi[k] = encode_multiple_scattering(irradiance ? sky_irradiance : multiple);
    psi[ATMOSPHERE_TABLE_OUTPUTS + k] = anisotropy;
  }
}
