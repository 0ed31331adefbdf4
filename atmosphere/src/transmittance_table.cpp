#include "transmittance_table.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <thread>

#include "atmosphere/spectrum.h"
#include "shader_functions.h"
#include "shader_uniforms.h"

namespace atmosphere {
namespace {

shader::sampler2DArray sampler_of(const TransmittanceTable& table) {
  shader::sampler2DArray s;
  s.data = table.data.data();
  s.width = table.width;
  s.height = table.height;
  s.layers = table.layers;
  return s;
}

// The wavelength-independent part of the shader parameters the lookups need.
shader::AtmosphereParameters mapping_of(const TransmittanceTable& table) {
  shader::AtmosphereParameters a{};
  a.bottom_radius = table.bottom_radius_m;
  a.top_radius = table.top_radius_m;
  a.transmittance_width = table.width;
  a.transmittance_height = table.height;
  return a;
}

Status check_inputs(const AtmosphereParams& params, const std::vector<double>& wavelengths_nm,
                    const TransmittanceTableOptions& options) {
  if (Status s = validate(params); !s.ok()) return s;
  std::ostringstream error;
  if (wavelengths_nm.empty()) error << "wavelengths_nm: empty; give at least one wavelength\n";
  for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) {
    const double w = wavelengths_nm[i];
    if (!(w >= kMinWavelengthNm && w <= kMaxWavelengthNm)) {
      error << "wavelengths_nm[" << i << "]: " << w << " nm is outside [" << kMinWavelengthNm
            << ", " << kMaxWavelengthNm << "] nm\n";
    }
  }
  if (options.width < 2) error << "width: " << options.width << " is below 2 texels\n";
  if (options.height < 2) error << "height: " << options.height << " is below 2 texels\n";
  if (options.samples < 1) error << "samples: " << options.samples << " is below 1\n";
  if (options.threads < 0) error << "threads: " << options.threads << " is negative\n";
  std::string message = error.str();
  if (message.empty()) return Status::ok_status();
  message.pop_back();
  return Error{"transmittance table: " + message};
}

}  // namespace

const float* TransmittanceTable::layer_data(int layer) const {
  return data.data() + static_cast<std::size_t>(layer) * static_cast<std::size_t>(width) *
                           static_cast<std::size_t>(height) * 4;
}

double TransmittanceTable::transmittance_to_top(int wavelength_index, double r_m, double mu) const {
  const shader::vec4 t = shader::get_transmittance_to_top_atmosphere_boundary(
      mapping_of(*this), sampler_of(*this), wavelength_index / 4, static_cast<float>(r_m),
      static_cast<float>(mu));
  return static_cast<double>(t[wavelength_index % 4]);
}

double TransmittanceTable::transmittance_to_boundary(int wavelength_index, double r_m,
                                                     double mu) const {
  const shader::vec4 t = shader::get_transmittance_to_nearest_atmosphere_boundary(
      mapping_of(*this), sampler_of(*this), wavelength_index / 4, static_cast<float>(r_m),
      static_cast<float>(mu));
  return static_cast<double>(t[wavelength_index % 4]);
}

bool TransmittanceTable::meets_ground(double r_m, double mu) const {
  return shader::ray_intersects_ground(mapping_of(*this), static_cast<float>(r_m),
                                       static_cast<float>(mu));
}

Result<TransmittanceTable> build_transmittance_table(const AtmosphereParams& params,
                                                     const std::vector<double>& wavelengths_nm,
                                                     const TransmittanceTableOptions& options) {
  if (Status s = check_inputs(params, wavelengths_nm, options); !s.ok()) {
    return Error{s.message()};
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<shader::AtmosphereBand> bands = make_atmosphere_bands(params, wavelengths_nm);
  const shader::AtmosphereParameters atmosphere = make_atmosphere_parameters(
      params, static_cast<int>(bands.size()), options.width, options.height);

  TransmittanceTable table;
  table.width = options.width;
  table.height = options.height;
  table.layers = static_cast<int>(bands.size());
  table.wavelengths_nm = wavelengths_nm;
  table.bottom_radius_m = atmosphere.bottom_radius;
  table.top_radius_m = atmosphere.top_radius;
  const std::size_t layer_floats =
      static_cast<std::size_t>(table.width) * static_cast<std::size_t>(table.height) * 4;
  table.data.assign(layer_floats * bands.size(), 0.0f);

  // Each texel's column densities do not depend on wavelength, so they are
  // integrated once and turned into every band's optical depth with
  // get_extinction: the same maths as the GPU's build
  // (gl/passes/transmittance_table_pass.h), one quadrature for every band.
  auto build_rows = [&](int row_begin, int row_end) {
    for (int j = row_begin; j < row_end; ++j) {
      for (int i = 0; i < table.width; ++i) {
        const shader::vec3 column = shader::compute_transmittance_table_texel_column(
            atmosphere, shader::vec2(static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f),
            options.samples);
        const std::size_t texel =
            (static_cast<std::size_t>(j) * static_cast<std::size_t>(table.width) +
             static_cast<std::size_t>(i)) *
            4;
        for (std::size_t k = 0; k < bands.size(); ++k) {
          const shader::vec4 tau = shader::get_extinction(bands[k], column);
          float* out = table.data.data() + k * layer_floats + texel;
          for (int c = 0; c < 4; ++c) out[c] = tau[c];
        }
      }
    }
  };

  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, table.height);
  if (threads == 1) {
    build_rows(0, table.height);
  } else {
    // Interleaved blocks of rows would balance better, but every row costs the
    // same (the quadrature has a fixed node count), so contiguous blocks do.
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) {
      const int begin = table.height * t / threads;
      const int end = table.height * (t + 1) / threads;
      workers.emplace_back(build_rows, begin, end);
    }
    for (std::thread& w : workers) w.join();
  }
  table.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return table;
}

std::vector<double> transmittance_table_key(const AtmosphereParams& params,
                                            const std::vector<double>& wavelengths_nm,
                                            const TransmittanceTableOptions& options) {
  std::vector<double> key;
  if (!validate(params).ok()) return key;
  const std::vector<shader::AtmosphereBand> bands = make_atmosphere_bands(params, wavelengths_nm);
  const shader::AtmosphereParameters a = make_atmosphere_parameters(
      params, static_cast<int>(bands.size()), options.width, options.height);
  key = {a.bottom_radius, a.top_radius, static_cast<double>(options.width),
         static_cast<double>(options.height), static_cast<double>(options.samples)};
  for (const shader::DensityProfile* p : {&a.rayleigh_density, &a.mie_density, &a.ozone_density}) {
    key.insert(key.end(),
               {static_cast<double>(p->type), p->scale_height, p->center, p->half_width});
  }
  for (const shader::AtmosphereBand& b : bands) {
    for (int c = 0; c < 4; ++c) {
      key.insert(key.end(), {b.rayleigh_scattering[c], b.mie_extinction[c], b.ozone_absorption[c]});
    }
  }
  key.insert(key.end(), wavelengths_nm.begin(), wavelengths_nm.end());
  return key;
}

Result<TransmittanceTableCache::Lookup> TransmittanceTableCache::get(
    const AtmosphereParams& params, const std::vector<double>& wavelengths_nm,
    const TransmittanceTableOptions& options) {
  std::vector<double> key = transmittance_table_key(params, wavelengths_nm, options);
  if (table_ != nullptr && !key.empty() && key == key_) return Lookup{table_.get(), false};

  Result<TransmittanceTable> built = build_transmittance_table(params, wavelengths_nm, options);
  if (!built.ok()) return Error{built.message()};
  table_ = std::make_unique<TransmittanceTable>(std::move(built).value());
  key_ = std::move(key);
  ++builds_;
  return Lookup{table_.get(), true};
}

void TransmittanceTableCache::clear() {
  table_.reset();
  key_.clear();
}

}  // namespace atmosphere
