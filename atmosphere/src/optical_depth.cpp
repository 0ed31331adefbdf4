#include "atmosphere/optical_depth.h"

#include "atmosphere/geometry.h"
#include "path_quadrature.h"

namespace atmosphere {

SampledAtmosphere sample_atmosphere(const AtmosphereParams& params,
                                    const std::vector<double>& wavelengths_nm) {
  SampledAtmosphere s;
  s.wavelengths_nm = wavelengths_nm;
  const std::vector<double> zero(wavelengths_nm.size(), 0.0);
  s.rayleigh_scattering_per_m =
      params.rayleigh ? params.rayleigh->scattering_per_m.sample(wavelengths_nm) : zero;
  s.mie_scattering_per_m = params.mie ? params.mie->scattering_per_m.sample(wavelengths_nm) : zero;
  s.mie_extinction_per_m = params.mie ? params.mie->extinction_per_m.sample(wavelengths_nm) : zero;
  s.ozone_absorption_per_m =
      params.ozone ? params.ozone->absorption_per_m.sample(wavelengths_nm) : zero;
  s.ground_albedo = params.ground_albedo.sample(wavelengths_nm);
  s.solar_irradiance = params.solar_irradiance.sample(wavelengths_nm);
  s.fog_extinction_per_m = zero;
  s.fog_scattering_per_m = zero;
  s.fog_ambient_radiance = zero;
  if (params.fog && params.fog->mode == FogMode::kMedium) {
    s.fog_extinction_per_m = params.fog->extinction_per_m.sample(wavelengths_nm);
    const std::vector<double> albedo = params.fog->albedo.sample(wavelengths_nm);
    for (size_t i = 0; i < wavelengths_nm.size(); ++i) {
      s.fog_scattering_per_m[i] = albedo[i] * s.fog_extinction_per_m[i];
    }
    s.fog_ambient_radiance = params.fog->ambient_radiance.sample(wavelengths_nm);
  }
  return s;
}

ColumnDensity densities_at(const AtmosphereParams& params, double altitude_m) {
  ColumnDensity d;
  if (params.rayleigh) d.rayleigh_m = density(params.rayleigh->density, altitude_m);
  if (params.mie) d.mie_m = density(params.mie->density, altitude_m);
  if (params.ozone) d.ozone_m = density(params.ozone->density, altitude_m);
  if (params.fog && params.fog->mode == FogMode::kMedium) {
    d.fog_m = density(params.fog->density, altitude_m);
  }
  return d;
}

ColumnDensity column_density(const AtmosphereParams& params, double r, double mu, double length_m,
                             int samples) {
  thread_local std::vector<detail::PathNode> nodes;
  detail::path_nodes(0.0, length_m, -r * mu, samples, nodes);
  ColumnDensity column;
  for (const auto& node : nodes) {
    column +=
        densities_at(params, radius_at(r, mu, node.t_m) - params.bottom_radius_m) * node.weight_m;
  }
  return column;
}

ColumnDensity column_density_to_boundary(const AtmosphereParams& params, double r, double mu,
                                         int samples) {
  const double length = ray_meets_ground(r, mu, params.bottom_radius_m)
                            ? distance_to_ground(r, mu, params.bottom_radius_m)
                            : distance_to_top(r, mu, params.top_radius_m);
  return column_density(params, r, mu, length, samples);
}

std::vector<double> optical_depth(const SampledAtmosphere& a, const ColumnDensity& column) {
  std::vector<double> tau(a.wavelengths_nm.size());
  for (size_t i = 0; i < tau.size(); ++i) {
    tau[i] = a.rayleigh_scattering_per_m[i] * column.rayleigh_m +
             a.mie_extinction_per_m[i] * column.mie_m +
             a.ozone_absorption_per_m[i] * column.ozone_m +
             a.fog_extinction_per_m[i] * column.fog_m;
  }
  return tau;
}

}  // namespace atmosphere
