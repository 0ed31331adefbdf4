#include "shader_uniforms.h"

#include <algorithm>
#include <cstddef>
#include <limits>

#include "atmosphere/colour.h"
#include "atmosphere/optical_depth.h"

namespace atmosphere {

shader::DensityProfile make_density_profile(const DensityProfile& p) {
  shader::DensityProfile out{};
  switch (p.type) {
    case DensityProfile::Type::kExponential:
      out.type = shader::kDensityExponential;
      break;
    case DensityProfile::Type::kTent:
      out.type = shader::kDensityTent;
      break;
    case DensityProfile::Type::kConstant:
      out.type = shader::kDensityConstant;
      break;
  }
  out.scale_height = static_cast<float>(p.scale_height_m);
  out.center = static_cast<float>(p.center_m);
  out.half_width = static_cast<float>(p.half_width_m);
  return out;
}

shader::AtmosphereParameters make_atmosphere_parameters(const AtmosphereParams& params, int bands,
                                                        int table_width, int table_height) {
  shader::AtmosphereParameters a{};
  a.bottom_radius = static_cast<float>(params.bottom_radius_m);
  a.top_radius = static_cast<float>(params.top_radius_m);
  a.sun_angular_radius = static_cast<float>(params.sun_angular_radius_rad);
  // An absent medium keeps the constant profile; its coefficients are zero.
  const shader::DensityProfile constant = make_density_profile(DensityProfile::constant());
  a.rayleigh_density = params.rayleigh ? make_density_profile(params.rayleigh->density) : constant;
  a.mie_density = params.mie ? make_density_profile(params.mie->density) : constant;
  a.ozone_density = params.ozone ? make_density_profile(params.ozone->density) : constant;
  a.mie_phase_model = shader::kPhaseHenyeyGreenstein;
  if (params.mie) {
    a.mie_g = static_cast<float>(params.mie->g);
    if (params.mie->phase_model == MiePhaseModel::kCornetteShanks) {
      a.mie_phase_model = shader::kPhaseCornetteShanks;
    }
  }
  a.transmittance_width = table_width;
  a.transmittance_height = table_height;
  a.band_count = bands;
  return a;
}

shader::FogParameters make_fog_parameters(const AtmosphereParams& params) {
  shader::FogParameters f{};
  f.mode = shader::kFogNone;
  f.profile = make_density_profile(DensityProfile::constant());
  f.cutoff_column = std::numeric_limits<float>::max();
  if (!params.fog) return f;
  const FogParams& fog = *params.fog;
  switch (fog.mode) {
    case FogMode::kLinear:
      f.mode = shader::kFogLinear;
      break;
    case FogMode::kExp:
      f.mode = shader::kFogExp;
      break;
    case FogMode::kExp2:
      f.mode = shader::kFogExp2;
      break;
    case FogMode::kMedium:
      f.mode = shader::kFogMedium;
      break;
  }
  f.distance = fog.distance == FogDistance::kRadial ? shader::kFogRadial : shader::kFogEyePlane;
  f.start = static_cast<float>(fog.start_m);
  f.end = static_cast<float>(fog.end_m);
  f.density = static_cast<float>(fog.density_per_m);
  f.colour = glm::vec4(glm::vec3(fog.colour), 0.0f);
  if (fog.mode == FogMode::kMedium) {
    f.g = static_cast<float>(fog.g);
    f.start_distance = static_cast<float>(fog.start_distance_m);
    f.cutoff_column = static_cast<float>(
        std::min(fog_cutoff_column_m(fog), static_cast<double>(std::numeric_limits<float>::max())));
    f.max_extinction = static_cast<float>(fog_max_extinction_per_m(fog));
    f.profile = make_density_profile(fog.density);
  }
  return f;
}

std::vector<shader::AtmosphereBand> make_atmosphere_bands(
    const AtmosphereParams& params, const std::vector<double>& wavelengths_nm) {
  const SampledAtmosphere s = sample_atmosphere(params, wavelengths_nm);
  std::vector<shader::AtmosphereBand> bands(
      static_cast<std::size_t>(band_count(static_cast<int>(wavelengths_nm.size()))),
      shader::AtmosphereBand{});
  for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) {
    shader::AtmosphereBand& band = bands[i / 4];
    const auto lane = static_cast<glm::length_t>(i % 4);
    auto set = [&](glm::vec4& v, double value) { v[lane] = static_cast<float>(value); };
    set(band.rayleigh_scattering, s.rayleigh_scattering_per_m[i]);
    set(band.mie_scattering, s.mie_scattering_per_m[i]);
    set(band.mie_extinction, s.mie_extinction_per_m[i]);
    set(band.ozone_absorption, s.ozone_absorption_per_m[i]);
    set(band.solar_irradiance, s.solar_irradiance[i]);
    set(band.ground_albedo, s.ground_albedo[i]);
    set(band.fog_extinction, s.fog_extinction_per_m[i]);
    set(band.fog_scattering, s.fog_scattering_per_m[i]);
    set(band.fog_ambient_radiance, s.fog_ambient_radiance[i]);
  }
  return bands;
}

std::vector<shader::BandColour> make_band_colours(const std::vector<glm::dvec3>& xyz_weights) {
  const std::vector<glm::dvec3> transmittance = transmittance_to_linear_srgb_weights(xyz_weights);
  std::vector<shader::BandColour> colours(
      static_cast<std::size_t>(band_count(static_cast<int>(xyz_weights.size()))),
      shader::BandColour{});
  for (std::size_t i = 0; i < xyz_weights.size(); ++i) {
    shader::BandColour& c = colours[i / 4];
    const auto lane = static_cast<glm::length_t>(i % 4);
    const glm::dvec3 radiance = xyz_to_linear_srgb(xyz_weights[i]);
    c.radiance_to_red[lane] = static_cast<float>(radiance.x);
    c.radiance_to_green[lane] = static_cast<float>(radiance.y);
    c.radiance_to_blue[lane] = static_cast<float>(radiance.z);
    c.transmittance_to_red[lane] = static_cast<float>(transmittance[i].x);
    c.transmittance_to_green[lane] = static_cast<float>(transmittance[i].y);
    c.transmittance_to_blue[lane] = static_cast<float>(transmittance[i].z);
  }
  return colours;
}

shader::AtmosphereUniforms make_atmosphere_uniforms(const AtmosphereParams& params,
                                                    const std::vector<double>& wavelengths_nm,
                                                    const std::vector<glm::dvec3>& xyz_weights,
                                                    int table_width, int table_height) {
  shader::AtmosphereUniforms u{};
  const std::vector<shader::AtmosphereBand> bands = make_atmosphere_bands(params, wavelengths_nm);
  const std::vector<shader::BandColour> colours = make_band_colours(xyz_weights);
  u.atmosphere =
      make_atmosphere_parameters(params, static_cast<int>(bands.size()), table_width, table_height);
  u.fog = make_fog_parameters(params);
  // Callers keep to kMaxBands bands (ColourSettings::kMaxWavelengths); the
  // copy never writes past the arrays either way.
  const auto n = std::min<std::size_t>(bands.size(), shader::kMaxBands);
  std::copy_n(bands.begin(), n, u.bands);
  std::copy_n(colours.begin(), std::min(colours.size(), n), u.colours);
  return u;
}

}  // namespace atmosphere
