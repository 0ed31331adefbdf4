// colour.glsl -- bands of wavelengths to linear sRGB, and the output encoding.
// Rules of the shared source: see geometry.glsl.
#ifndef ATMOSPHERE_COLOUR_GLSL
#define ATMOSPHERE_COLOUR_GLSL

#include "params.glsl"
#ifndef ATMOSPHERE_CPP
#include "uniforms.glsl"
#endif

// Linear sRGB (cd m^-2) of one band's radiance (W m^-2 sr^-1 nm^-1 per lane).
vec3 get_band_radiance_rgb(IN(BandColour) colour, vec4 radiance) {
  return vec3(dot(colour.radiance_to_red, radiance), dot(colour.radiance_to_green, radiance),
              dot(colour.radiance_to_blue, radiance));
}

// One band's part of a transmittance as it acts on linear sRGB (colour.h's
// transmittance_to_linear_srgb_weights; the bands' parts add up to it).
vec3 get_band_transmittance_rgb(IN(BandColour) colour, vec4 transmittance) {
  return vec3(dot(colour.transmittance_to_red, transmittance),
              dot(colour.transmittance_to_green, transmittance),
              dot(colour.transmittance_to_blue, transmittance));
}

// The sRGB transfer function (IEC 61966-2-1) of a linear value in [0, 1].
float srgb_encode(float x) {
  x = clamp(x, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * pow(x, 1.0f / 2.4f) - 0.055f;
}

// The output mode the sky pass is compiled for (a kOutput* code: llvmpipe runs
// both sides of a run-time test, and the tone map's exp and pow at every pixel
// of a linear target cost more than the sky-view lookup); on the CPU, the
// view's.
#ifdef ATMOSPHERE_CPP
#define ATMOSPHERE_OUTPUT_MODE (u_view.output_mode)
#endif

// What a pass writes for linear sRGB `rgb` (cd m^-2): the linear values, or
// colour.h's tone map 1 - exp(-exposure x) and the sRGB curve for 8-bit targets.
vec4 get_output_colour(ATMOSPHERE_VIEW_PARAMS vec3 rgb) {
  if (ATMOSPHERE_OUTPUT_MODE != kOutputToneMappedSrgb) return vec4(rgb.x, rgb.y, rgb.z, 1.0f);
  vec3 mapped = vec3(1.0f) - exp(-u_view.exposure * max(rgb, vec3(0.0f)));
  return vec4(srgb_encode(mapped.x), srgb_encode(mapped.y), srgb_encode(mapped.z), 1.0f);
}

#endif  // ATMOSPHERE_COLOUR_GLSL
