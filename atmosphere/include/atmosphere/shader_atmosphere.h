// The atmosphere as the shaders see it: plain floats, wavelengths packed in bands
// of four. The renderer uploads a ShaderAtmosphere as the GLSL uniforms declared in
// shaders/atmosphere_functions.glsl:
//
//   uniform AtmosphereParameters <name>;   // <- ShaderAtmosphere's scalar fields
//   uniform AtmosphereBand <bands>[N];     // <- ShaderAtmosphere::bands[k]
//
// Every field here has the same name as the GLSL struct member it fills (so
// "<name>.bottom_radius", "<name>.rayleigh_density.scale_height",
// "<bands>[k].mie_extinction", ...), and the library's CPU paths convert the same
// struct into the C++ copies of those GLSL structs, so both sides always see the
// same numbers.
//
// Band packing: wavelength i is lane i % 4 of band i / 4; unused lanes of the last
// band hold zero coefficients (they see no medium and no sun). The RGB mode is the
// three wavelengths rgb_wavelengths_nm() = {680, 550, 440} in lanes 0, 1, 2 of one
// band; a spectral mode with N wavelengths has ceil(N / 4) bands.
#pragma once

#include <glm/vec4.hpp>
#include <vector>

#include "atmosphere/params.h"

namespace atmosphere {

// The RGB mode's wavelengths, nm: red, green, blue in lanes 0, 1, 2.
std::vector<double> rgb_wavelengths_nm();

// Bands needed for `wavelength_count` wavelengths: ceil(count / 4).
constexpr int band_count(int wavelength_count) { return (wavelength_count + 3) / 4; }

// A density profile (profile.h) in floats. type: 0 exponential, 1 tent, 2 constant.
struct ShaderDensityProfile {
  int type = 2;
  float scale_height = 1.0f;  // m
  float center = 0.0f;        // m
  float half_width = 1.0f;    // m
};

// One band of four wavelengths. Coefficients in m^-1 at density 1 (zero for an
// absent medium), solar irradiance in W m^-2 nm^-1, albedo in [0, 1].
struct ShaderBand {
  glm::vec4 rayleigh_scattering{0.0f};
  glm::vec4 mie_scattering{0.0f};
  glm::vec4 mie_extinction{0.0f};
  glm::vec4 ozone_absorption{0.0f};
  glm::vec4 solar_irradiance{0.0f};
  glm::vec4 ground_albedo{0.0f};
};

struct ShaderAtmosphere {
  float bottom_radius = 6360e3f;  // m
  float top_radius = 6420e3f;     // m
  ShaderDensityProfile rayleigh_density;
  ShaderDensityProfile mie_density;
  ShaderDensityProfile ozone_density;
  int mie_phase_model = 0;  // 0 Henyey-Greenstein, 1 Cornette-Shanks
  float mie_g = 0.0f;
  float sun_angular_radius = 0.004675f;  // rad
  int transmittance_width = 0;           // the transmittance table's size, texels
  int transmittance_height = 0;

  std::vector<double> wavelengths_nm;  // lane i % 4 of band i / 4
  std::vector<ShaderBand> bands;       // band_count(wavelengths_nm.size())
};

// The shader form of `params` (which must be valid) at `wavelengths_nm`, for a
// transmittance table of width x height texels.
ShaderAtmosphere make_shader_atmosphere(const AtmosphereParams& params,
                                        const std::vector<double>& wavelengths_nm,
                                        int transmittance_width, int transmittance_height);

}  // namespace atmosphere
