#include "sun_light.h"

#include <cmath>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/optical_depth.h"

namespace example_engine {

SunLight sun_light(const atmosphere::AtmosphereParams& params, double altitude_m,
                   double elevation_rad) {
  // 48 wavelengths, 10 nm apart over the visible range: far more than the
  // colour of a smooth transmittance spectrum needs.
  std::vector<double> wavelengths_nm;
  for (double nm = 360.0; nm <= 830.0; nm += 10.0) wavelengths_nm.push_back(nm);
  const atmosphere::SampledAtmosphere sampled =
      atmosphere::sample_atmosphere(params, wavelengths_nm);

  const double r = params.bottom_radius_m + altitude_m;
  const double mu = std::sin(elevation_rad);
  // Below the horizon the ray toward the sun may meet the ground: no sunlight.
  const double ground = r * r * (mu * mu - 1.0) + params.bottom_radius_m * params.bottom_radius_m;
  SunLight light;
  if (mu < 0.0 && ground >= 0.0) return light;

  const std::vector<double> tau =
      atmosphere::optical_depth(sampled, atmosphere::column_density_to_boundary(params, r, mu));
  std::vector<double> irradiance(wavelengths_nm.size());
  for (size_t i = 0; i < irradiance.size(); ++i) {
    irradiance[i] = sampled.solar_irradiance[i] * std::exp(-tau[i]);  // W m^-2 nm^-1
  }
  // The CIE weights turn W m^-2 sr^-1 nm^-1 into cd m^-2, and so W m^-2 nm^-1
  // into lx.
  const glm::dvec3 xyz =
      atmosphere::spectrum_to_xyz(atmosphere::spectrum_to_xyz_weights(wavelengths_nm), irradiance);
  light.illuminance_lux = atmosphere::xyz_to_linear_srgb(xyz);
  return light;
}

}  // namespace example_engine
