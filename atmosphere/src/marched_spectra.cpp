#include "marched_spectra.h"

#include <algorithm>

#include "shader_functions.h"
#include "shader_uniforms.h"

namespace atmosphere {

MarchedSpectra::MarchedSpectra(const AtmosphereParams& params,
                               const std::vector<double>& wavelengths_nm,
                               const MarchedSpectraOptions& options)
    : bottom_radius_m_(params.bottom_radius_m), wavelengths_(wavelengths_nm.size()) {
  std::vector<double> padded;
  for (std::size_t i = 0; i < wavelengths_nm.size(); i += 3) {
    for (std::size_t lane = 0; lane < 4; ++lane) {
      const std::size_t j = lane < 3 && i + lane < wavelengths_nm.size() ? i + lane : i;
      padded.push_back(wavelengths_nm[j]);
    }
  }
  TransmittanceTableOptions table_options;
  table_options.width = options.table_width;
  table_options.height = options.table_height;
  table_options.samples = options.table_samples;
  table_options.threads = 1;
  table_ = build_transmittance_table(params, padded, table_options).value();

  const std::vector<shader::AtmosphereBand> bands = make_atmosphere_bands(params, padded);
  shader::AtmosphereUniforms base{};
  base.atmosphere = make_atmosphere_parameters(params, 1, table_.width, table_.height);
  base.fog = make_fog_parameters(params);
  base.colours[0].radiance_to_red = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
  base.colours[0].radiance_to_green = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  base.colours[0].radiance_to_blue = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
  for (const shader::AtmosphereBand& band : bands) {
    groups_.push_back(base);
    groups_.back().bands[0] = band;
  }
  view_.view_samples = options.view_samples;
  view_.shadow_samples = 1;
  view_.ground = 1;
}

std::vector<double> MarchedSpectra::radiance(double altitude_m, const glm::dvec3& direction,
                                             const glm::dvec3& sun, bool sun_disk) const {
  shader::ViewParameters view = view_;
  view.sun_disk = sun_disk ? 1 : 0;
  view.camera = glm::vec4(0.0f, 0.0f, static_cast<float>(bottom_radius_m_ + altitude_m),
                          static_cast<float>(altitude_m));
  view.sun_direction = glm::vec4(glm::vec3(sun), 0.0f);
  std::vector<double> out(wavelengths_);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    shader::sampler2DArray layer;
    layer.data = table_.layer_data(static_cast<int>(g));
    layer.width = table_.width;
    layer.height = table_.height;
    layer.layers = 1;
    shader::ViewRay ray;
    shader::get_camera_view_ray(groups_[g], view, shader::vec3(direction), ray);
    const shader::vec3 l = shader::get_sky_radiance(groups_[g], view, layer, ray);
    for (std::size_t lane = 0; lane < 3 && 3 * g + lane < wavelengths_; ++lane) {
      out[3 * g + lane] = static_cast<double>(l[static_cast<glm::length_t>(lane)]);
    }
  }
  return out;
}

}  // namespace atmosphere
