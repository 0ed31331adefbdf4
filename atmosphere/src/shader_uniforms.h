// The shaders' uniform blocks (shader::AtmosphereUniforms, shaders/shared/
// params.glsl) built from the public parameters: the one place where the
// library's types become the shaders' floats, codes and bands.
//
// Band packing: wavelength i is lane i % 4 of band i / 4; unused lanes of the
// last band hold zero coefficients (they see no medium and no sun) and zero
// colour weights. The RGB mode is the three wavelengths rgb_wavelengths_nm() =
// {680, 550, 440} in lanes 0, 1, 2 of one band; a spectral mode with N
// wavelengths has ceil(N / 4) bands.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "atmosphere/params.h"
#include "shader_types.h"

namespace atmosphere {

// Bands needed for `wavelength_count` wavelengths: ceil(count / 4).
constexpr int band_count(int wavelength_count) { return (wavelength_count + 3) / 4; }

shader::DensityProfile make_density_profile(const DensityProfile& profile);

// The wavelength-independent parameters of `params` (valid), for `bands` bands
// and a transmittance table of width x height texels.
shader::AtmosphereParameters make_atmosphere_parameters(const AtmosphereParams& params, int bands,
                                                        int table_width, int table_height);

// The fog of `params` (kFogNone without one).
shader::FogParameters make_fog_parameters(const AtmosphereParams& params);

// The coefficients of `params` at `wavelengths_nm` (1 .. 4 kMaxBands of them).
std::vector<shader::AtmosphereBand> make_atmosphere_bands(
    const AtmosphereParams& params, const std::vector<double>& wavelengths_nm);

// The colour weights of samples whose XYZ weights are `xyz_weights` (colour.h).
std::vector<shader::BandColour> make_band_colours(const std::vector<glm::dvec3>& xyz_weights);

// The whole atmosphere block.
shader::AtmosphereUniforms make_atmosphere_uniforms(const AtmosphereParams& params,
                                                    const std::vector<double>& wavelengths_nm,
                                                    const std::vector<glm::dvec3>& xyz_weights,
                                                    int table_width, int table_height);

}  // namespace atmosphere
