#include "multiple_scattering_table.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "shader_functions.h"

namespace atmosphere {

shader::sampler2DArray MultipleScatteringTable::sampler(int first_layer) const {
  shader::sampler2DArray s;
  s.data = data.data() + static_cast<std::size_t>(first_layer) * static_cast<std::size_t>(width) *
                             static_cast<std::size_t>(height) * 4;
  s.width = width;
  s.height = height;
  s.layers = layers - first_layer;
  return s;
}

MultipleScatteringTable build_multiple_scattering_table(shader::AtmosphereUniforms& uniforms,
                                                        const shader::sampler2DArray& transmittance,
                                                        const QualitySettings& quality,
                                                        int threads) {
  const auto begin = std::chrono::steady_clock::now();
  uniforms.atmosphere.multiple_scattering_width = quality.multiple_scattering_width;
  uniforms.atmosphere.multiple_scattering_height = quality.multiple_scattering_height;
  MultipleScatteringTable table;
  table.width = quality.multiple_scattering_width;
  table.height = quality.multiple_scattering_height + 1;  // and the irradiance row
  const int bands = uniforms.atmosphere.band_count;
  table.layers = 2 * bands;  // ln Psi, then the anisotropy, per band
  table.data.assign(static_cast<std::size_t>(table.width) * static_cast<std::size_t>(table.height) *
                        static_cast<std::size_t>(table.layers) * 4,
                    0.0f);
  const bool with_fog = uniforms.fog.mode == shader::kFogMedium;
  // Hillaire's table, then each iteration from the table before it.
  std::vector<float> previous;
  shader::sampler2DArray previous_sampler;
  bool iterate = false;
  const auto rows = [&](int first, int last) {
    for (int j = first; j < last; ++j) {
      for (int i = 0; i < table.width; ++i) {
        float h = 0.0f;
        float mu_s = 0.0f;
        const shader::vec2 centre(static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f);
        shader::get_multiple_scattering_texel_h_mu_s(uniforms.atmosphere, centre, h, mu_s);
        const bool irradiance = shader::is_sky_irradiance_texel(uniforms.atmosphere, centre);
        for (int k = 0; k < bands; ++k) {
          shader::vec4 multiple;
          shader::vec4 anisotropy;
          shader::vec4 sky_irradiance;
          shader::compute_multiple_scattering(
              uniforms.atmosphere, uniforms.fog, uniforms.bands[k], transmittance, previous_sampler,
              iterate, k, h, mu_s, quality.multiple_scattering_zenith_directions,
              quality.multiple_scattering_azimuth_directions, quality.multiple_scattering_samples,
              with_fog, multiple, anisotropy, sky_irradiance);
          const shader::vec4 psi =
              shader::encode_multiple_scattering(irradiance ? sky_irradiance : multiple);
          const auto texel = [&](int layer) {
            return table.data.data() +
                   ((static_cast<std::size_t>(layer) * static_cast<std::size_t>(table.height) +
                     static_cast<std::size_t>(j)) *
                        static_cast<std::size_t>(table.width) +
                    static_cast<std::size_t>(i)) *
                       4;
          };
          for (int c = 0; c < 4; ++c) {
            texel(k)[c] = psi[c];
            texel(bands + k)[c] = anisotropy[c];
          }
        }
      }
    }
  };
  int count = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  count = std::clamp(count, 1, table.height);
  for (int pass = 0; pass <= quality.multiple_scattering_iterations; ++pass) {
    if (pass > 0) {
      previous = table.data;
      previous_sampler = table.sampler();
      previous_sampler.data = previous.data();
      iterate = true;
    }
    std::vector<std::thread> workers;
    for (int t = 1; t < count; ++t) {
      workers.emplace_back(rows, table.height * t / count, table.height * (t + 1) / count);
    }
    rows(0, table.height / count);
    for (std::thread& w : workers) w.join();
  }
  table.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return table;
}

}  // namespace atmosphere
