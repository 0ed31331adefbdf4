#include "marched_spectra.h"

#include <algorithm>

#include "shader_functions.h"
#include "shader_uniforms.h"

namespace atmosphere {

std::vector<MarchedGroup> radiance_groups(const std::vector<double>& wavelengths_nm) {
  std::vector<MarchedGroup> groups;
  for (std::size_t i = 0; i < wavelengths_nm.size(); i += 3) {
    MarchedGroup g;
    for (std::size_t lane = 0; lane < 3 && i + lane < wavelengths_nm.size(); ++lane) {
      g.wavelengths_nm.push_back(wavelengths_nm[i + lane]);
      glm::dvec3 w(0.0);
      w[static_cast<glm::length_t>(lane)] = 1.0;
      g.weights.push_back(w);
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

MarchedSpectra::MarchedSpectra(const AtmosphereParams& params,
                               const std::vector<MarchedGroup>& groups,
                               const MarchedSpectraOptions& options)
    : bottom_radius_m_(params.bottom_radius_m) {
  // Each group's wavelengths padded to whole bands of four (the padding a copy
  // of its first wavelength, weighted 0), all groups in one table.
  std::vector<double> all;
  std::vector<std::vector<double>> padded(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    padded[g] = groups[g].wavelengths_nm;
    if (padded[g].empty()) padded[g].push_back(kMinWavelengthNm);
    while (padded[g].size() % 4 != 0) padded[g].push_back(padded[g].front());
    first_layers_.push_back(static_cast<int>(all.size() / 4));
    all.insert(all.end(), padded[g].begin(), padded[g].end());
  }
  TransmittanceTableOptions table_options;
  table_options.width = options.table_width;
  table_options.height = options.table_height;
  table_options.samples = options.table_samples;
  table_options.threads = 1;
  table_ = build_transmittance_table(params, all, table_options).value();

  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::vector<shader::AtmosphereBand> bands = make_atmosphere_bands(params, padded[g]);
    shader::AtmosphereUniforms u{};
    const int count = std::min(static_cast<int>(bands.size()), shader::kMaxBands);
    u.atmosphere = make_atmosphere_parameters(params, count, table_.width, table_.height);
    u.fog = make_fog_parameters(params);
    std::copy_n(bands.begin(), count, u.bands);
    for (std::size_t i = 0; i < groups[g].weights.size() && i < 4 * shader::kMaxBands; ++i) {
      shader::BandColour& c = u.colours[i / 4];
      const auto lane = static_cast<glm::length_t>(i % 4);
      c.radiance_to_red[lane] = static_cast<float>(groups[g].weights[i].x);
      c.radiance_to_green[lane] = static_cast<float>(groups[g].weights[i].y);
      c.radiance_to_blue[lane] = static_cast<float>(groups[g].weights[i].z);
    }
    groups_.push_back(u);
  }
  view_.view_samples = options.view_samples;
  view_.shadow_samples = 1;
  view_.ground = 1;
}

std::vector<glm::dvec3> MarchedSpectra::radiance(double altitude_m, const glm::dvec3& direction,
                                                 const glm::dvec3& sun, bool sun_disk) const {
  shader::ViewParameters view = view_;
  view.sun_disk = sun_disk ? 1 : 0;
  view.camera = glm::vec4(0.0f, 0.0f, static_cast<float>(bottom_radius_m_ + altitude_m),
                          static_cast<float>(altitude_m));
  view.sun_direction = glm::vec4(glm::vec3(sun), 0.0f);
  std::vector<glm::dvec3> out(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    shader::sampler2DArray layers;
    layers.data = table_.layer_data(first_layers_[g]);
    layers.width = table_.width;
    layers.height = table_.height;
    layers.layers = groups_[g].atmosphere.band_count;
    shader::ViewRay ray;
    shader::get_camera_view_ray(groups_[g], view, shader::vec3(direction), ray);
    // Single scattering: the fit's spectra need their shapes only (view_ has
    // multiple_scattering 0, so the empty table is never read).
    out[g] = glm::dvec3(
        shader::get_sky_radiance(groups_[g], view, layers, shader::sampler2DArray{}, ray));
  }
  return out;
}

}  // namespace atmosphere
