#include "atmosphere/shader_atmosphere.h"

#include <cstddef>

#include "atmosphere/optical_depth.h"

namespace atmosphere {

std::vector<double> rgb_wavelengths_nm() { return {680.0, 550.0, 440.0}; }

namespace {

ShaderDensityProfile to_shader_profile(const DensityProfile& p) {
  ShaderDensityProfile out;
  switch (p.type) {
    case DensityProfile::Type::kExponential:
      out.type = 0;
      break;
    case DensityProfile::Type::kTent:
      out.type = 1;
      break;
    case DensityProfile::Type::kConstant:
      out.type = 2;
      break;
  }
  out.scale_height = static_cast<float>(p.scale_height_m);
  out.center = static_cast<float>(p.center_m);
  out.half_width = static_cast<float>(p.half_width_m);
  return out;
}

}  // namespace

ShaderAtmosphere make_shader_atmosphere(const AtmosphereParams& params,
                                        const std::vector<double>& wavelengths_nm,
                                        int transmittance_width, int transmittance_height) {
  ShaderAtmosphere a;
  a.bottom_radius = static_cast<float>(params.bottom_radius_m);
  a.top_radius = static_cast<float>(params.top_radius_m);
  // An absent medium keeps the constant profile; its coefficients are zero.
  if (params.rayleigh) a.rayleigh_density = to_shader_profile(params.rayleigh->density);
  if (params.mie) {
    a.mie_density = to_shader_profile(params.mie->density);
    a.mie_phase_model = params.mie->phase_model == MiePhaseModel::kCornetteShanks ? 1 : 0;
    a.mie_g = static_cast<float>(params.mie->g);
  }
  if (params.ozone) a.ozone_density = to_shader_profile(params.ozone->density);
  a.sun_angular_radius = static_cast<float>(params.sun_angular_radius_rad);
  a.transmittance_width = transmittance_width;
  a.transmittance_height = transmittance_height;
  a.wavelengths_nm = wavelengths_nm;

  const SampledAtmosphere s = sample_atmosphere(params, wavelengths_nm);
  a.bands.resize(static_cast<std::size_t>(band_count(static_cast<int>(wavelengths_nm.size()))));
  for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) {
    ShaderBand& band = a.bands[i / 4];
    const auto lane = static_cast<glm::length_t>(i % 4);
    band.rayleigh_scattering[lane] = static_cast<float>(s.rayleigh_scattering_per_m[i]);
    band.mie_scattering[lane] = static_cast<float>(s.mie_scattering_per_m[i]);
    band.mie_extinction[lane] = static_cast<float>(s.mie_extinction_per_m[i]);
    band.ozone_absorption[lane] = static_cast<float>(s.ozone_absorption_per_m[i]);
    band.solar_irradiance[lane] = static_cast<float>(s.solar_irradiance[i]);
    band.ground_albedo[lane] = static_cast<float>(s.ground_albedo[i]);
  }
  return a;
}

}  // namespace atmosphere
