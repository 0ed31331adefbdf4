// The measured spectral tables embedded in the library (sources in
// atmosphere/data/*.csv): CIE 1931 2-degree colour-matching functions (5 nm),
// ASTM G-173 extraterrestrial solar irradiance and the ozone absorption cross
// section at 233 K (both 10 nm bins over 360-830 nm).
#pragma once

#include <glm/vec3.hpp>

#include "atmosphere/spectrum.h"

namespace atmosphere {

// x_bar, y_bar, z_bar at `lambda_nm` (linear between the 5 nm samples, 0 outside
// 360-830 nm).
glm::dvec3 cie1931_cmf(double lambda_nm);
// The CMF table itself: wavelengths in nm and the three functions.
struct CmfTable {
  std::vector<double> nm;
  std::vector<glm::dvec3> xyz_bar;
};
const CmfTable& cie1931_table();

// ASTM G-173 extraterrestrial spectral irradiance, W m^-2 nm^-1.
const SpectrumSpec& astm_g173_solar_irradiance();
// Ozone absorption cross section, m^2 per molecule.
const SpectrumSpec& ozone_cross_section_m2();

}  // namespace atmosphere
