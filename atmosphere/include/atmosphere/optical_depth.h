// Optical depth and transmittance in double precision by numerical quadrature.
// Each medium's optical depth is its coefficient times its column density (the
// integral of its relative density along the path), so one pass over a path
// gives the optical depth at every wavelength.
#pragma once

#include <vector>

#include "atmosphere/params.h"

namespace atmosphere {

// Integral of each medium's relative density along a path, in metres (or, from
// densities_at, the relative densities at a point, dimensionless).
struct ColumnDensity {
  double rayleigh_m = 0.0;
  double mie_m = 0.0;
  double ozone_m = 0.0;
  // The fog medium (FogMode::kMedium) at its plain density, as a shadow ray sees
  // it: a view ray's start distance and opacity cutoff are the integrator's to
  // apply. Zero without a fog medium, so that sums keep their fog-free values.
  double fog_m = 0.0;
};

// Sums and scalings of columns, per medium (a column is a vector over the media).
inline ColumnDensity operator+(const ColumnDensity& a, const ColumnDensity& b) {
  return {a.rayleigh_m + b.rayleigh_m, a.mie_m + b.mie_m, a.ozone_m + b.ozone_m, a.fog_m + b.fog_m};
}
inline ColumnDensity operator*(const ColumnDensity& c, double s) {
  return {c.rayleigh_m * s, c.mie_m * s, c.ozone_m * s, c.fog_m * s};
}
inline ColumnDensity& operator+=(ColumnDensity& a, const ColumnDensity& b) { return a = a + b; }

// The coefficients of an atmosphere sampled at a set of wavelengths.
struct SampledAtmosphere {
  std::vector<double> wavelengths_nm;
  std::vector<double> rayleigh_scattering_per_m;  // zero where the medium is absent
  std::vector<double> mie_scattering_per_m;
  std::vector<double> mie_extinction_per_m;
  std::vector<double> ozone_absorption_per_m;
  std::vector<double> ground_albedo;
  std::vector<double> solar_irradiance;  // W m^-2 nm^-1
  // The fog medium (FogMode::kMedium), zero otherwise: extinction and scattering
  // (albedo x extinction) at density 1, m^-1, and the ambient radiance lighting
  // it, W m^-2 sr^-1 nm^-1.
  std::vector<double> fog_extinction_per_m;
  std::vector<double> fog_scattering_per_m;
  std::vector<double> fog_ambient_radiance;
};
SampledAtmosphere sample_atmosphere(const AtmosphereParams& params,
                                    const std::vector<double>& wavelengths_nm);

// Default node count for the quadratures below; the error falls as 1/n^2
// (tests/test_optical_depth.cpp measures it).
constexpr int kDefaultPathSamples = 512;

// Column densities along the path from radius r, zenith cosine mu, over
// [0, length_m]. The nodes are placed by a quadratic map that is densest at the
// path's lowest point (its perigee, where every profile here is largest), split
// there so that altitude is monotonic on each part: this keeps grazing rays through
// the 1.2 km aerosol layer accurate with a few hundred nodes.
ColumnDensity column_density(const AtmosphereParams& params, double r, double mu, double length_m,
                             int samples = kDefaultPathSamples);
// Along the ray from (r, mu) to the top of the atmosphere or the ground, whichever
// comes first (r <= top).
ColumnDensity column_density_to_boundary(const AtmosphereParams& params, double r, double mu,
                                         int samples = kDefaultPathSamples);

// Optical depth at each sampled wavelength for a column density (the fog's
// extinction times fog_m included).
std::vector<double> optical_depth(const SampledAtmosphere& atmosphere, const ColumnDensity& column);

// Relative densities of the media at an altitude (the fog's plain density).
ColumnDensity densities_at(const AtmosphereParams& params, double altitude_m);

}  // namespace atmosphere
