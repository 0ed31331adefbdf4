// Colour: spectral radiance -> CIE 1931 XYZ (luminance Y in cd m^-2) -> linear
// sRGB (D65 white), then exposure, tone map and the sRGB transfer curve for 8-bit
// images.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace atmosphere {

// Weights w_i such that XYZ = sum_i w_i L(lambda_i), for radiance samples L in
// W m^-2 sr^-1 nm^-1 at `wavelengths_nm` (distinct, in any order; the weights
// come in the same order). The spectrum is reconstructed
// piecewise-linearly between the samples (constant beyond the ends) and integrated
// against the 5 nm CIE table, times 683 lm/W, so Y is a luminance in cd m^-2.
std::vector<glm::dvec3> spectrum_to_xyz_weights(const std::vector<double>& wavelengths_nm);
glm::dvec3 spectrum_to_xyz(const std::vector<glm::dvec3>& weights,
                           const std::vector<double>& radiance);

// Linear sRGB (IEC 61966-2-1, D65) from XYZ and back; units are kept (an XYZ in
// cd m^-2 gives linear sRGB in cd m^-2, with Y = luminance).
glm::dvec3 xyz_to_linear_srgb(const glm::dvec3& xyz);
glm::dvec3 linear_srgb_to_xyz(const glm::dvec3& rgb);
double luminance_of_linear_srgb(const glm::dvec3& rgb);

// How a spectral transmittance T(lambda) acts on a colour given in linear sRGB
// (a scene point seen through the air, a fog): channel c of the colour is
// multiplied by the transmittance of equal-energy white light as channel c sees
// it, T_c = sum_i m_ic T(lambda_i) with m_ic = (M w_i)_c / sum_j (M w_j)_c, for
// the XYZ weights w_i of the samples (spectrum_to_xyz_weights, or fitted ones)
// and M the XYZ -> linear sRGB matrix. A grey T gives T_c = T exactly. Returns
// the m_i (x, y, z = red, green, blue), in the order of `xyz_weights`.
std::vector<glm::dvec3> transmittance_to_linear_srgb_weights(
    const std::vector<glm::dvec3>& xyz_weights);
glm::dvec3 transmittance_to_linear_srgb(const std::vector<glm::dvec3>& weights,
                                        const std::vector<double>& transmittance);

// Tone map for display: 1 - exp(-exposure * x) per channel (exposure in
// cd^-1 m^2). It is monotonic, maps 0 to 0 and saturates smoothly toward 1.
constexpr double kDefaultExposure = 4.0e-4;
glm::dvec3 tone_map(const glm::dvec3& linear_srgb, double exposure);
// The sRGB transfer function (linear [0,1] -> encoded [0,1]) and 8-bit rounding.
double srgb_encode(double linear);
std::uint8_t to_srgb8(double linear);
// The inverse transfer function (encoded [0,1] -> linear [0,1], clamped), as a
// display reads an sRGB file: srgb_decode(srgb_encode(x)) == x within rounding.
double srgb_decode(double encoded);

}  // namespace atmosphere
