// uniforms.glsl -- the passes' uniforms (GLSL only; the shared files include
// it only when compiled as GLSL): std140 blocks of the structs of params.glsl,
// which the library fills from their C++ twins and binds to its uniform buffer
// binding points, the transmittance table (one layer of optical depth per
// band) and the sky-view table. See ATMOSPHERE_UNIFORMS_PARAMS in params.glsl.
#ifndef ATMOSPHERE_UNIFORMS_GLSL
#define ATMOSPHERE_UNIFORMS_GLSL

#include "params.glsl"

layout(std140) uniform AtmosphereBlock { AtmosphereUniforms u_atmosphere; };
layout(std140) uniform ViewBlock { ViewParameters u_view; };
uniform sampler2DArray u_transmittance;
// The multiple-scattering table (multiple_scattering.glsl), one layer of
// Psi_ms per band, for the passes that march.
uniform sampler2DArray u_multiple_scattering;
// The sky-view table (sky_view.glsl), one layer, for the sky pass that looks it
// up.
uniform sampler2D u_sky_view;

#endif  // ATMOSPHERE_UNIFORMS_GLSL
