#include "gl/gpu_atmosphere.h"

#include <chrono>
#include <cstring>
#include <string>

#include "atmosphere/colour.h"
#include "atmosphere/rgb_weights.h"
#include "atmosphere/spectrum.h"
#include "gl/core/gl_state.h"
#include "shader_uniforms.h"
#include "transmittance_table.h"

namespace atmosphere::gl {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
      .count();
}

// A uniform buffer of `bytes` bytes filled from `data`; the buffer is orphaned
// (glBufferData, not glBufferSubData), so a draw still reading the previous
// contents never stalls the upload.
void upload_buffer(const GlApi& gl, GLuint buffer, const void* data, std::size_t bytes) {
  gl.BindBuffer(GL_UNIFORM_BUFFER, buffer);
  gl.BufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_DRAW);
}

}  // namespace

GpuAtmosphere::GpuAtmosphere(const GlApi& gl, const RendererOptions& options)
    : gl_(gl), options_(options) {}

Status GpuAtmosphere::update(const AtmosphereParams& params, const ColourSettings& colour,
                             const QualitySettings& quality, bool changed, RenderReport& report) {
  if (!atmosphere_buffer_) atmosphere_buffer_ = make_buffer(gl_);
  if (!view_buffer_) view_buffer_ = make_buffer(gl_);
  if (!sampler_) sampler_ = make_linear_clamp_sampler(gl_);
  if (changed || !table_) {
    const std::vector<double>& wavelengths = colour.wavelengths_nm;
    // The colour weights. The RGB mode's three samples get XYZ weights fitted
    // to this atmosphere's spectra, refitted only when the fit's inputs change
    // (a GL fog mode is none of them); the spectral mode reconstructs its
    // spectrum between the samples.
    std::vector<glm::dvec3> xyz_weights;
    if (colour.mode == ColourMode::kRgb) {
      std::string key = params_to_json(sky_colour_fit_inputs(params));
      for (double nm : wavelengths) key += " " + std::to_string(nm);
      if (key != fit_key_) {
        SkyColourFit fit;
        if (ColourFitPass::handles(wavelengths)) {
          // The training spectra marched on the GPU.
          if (!colour_fit_) {
            Result<TablePath> path = choose_table_path(gl_, options_.table_build);
            if (!path) return Error{path.message()};
            Result<ColourFitPass> created = ColourFitPass::create(gl_, bindings(), *path);
            if (!created) return Error{created.message()};
            colour_fit_.emplace(std::move(created).value());
          }
          bool built_program = false;
          Result<SkyColourFit> fitted = colour_fit_->fit(params, wavelengths, built_program);
          if (!fitted) return Error{fitted.message()};
          fit = std::move(fitted).value();
          if (built_program) report.program_built = true;
        } else {
          fit = fit_sky_xyz_weights(params, wavelengths);
        }
        fit_weights_ = fit.xyz_weights;
        fit_key_ = std::move(key);
        report.colour_fit_built = true;
        report.colour_fit_ms = fit.seconds * 1e3;
      }
      xyz_weights = fit_weights_;
    } else {
      xyz_weights = spectrum_to_xyz_weights(wavelengths);
    }

    // The atmosphere block (which the table is built from).
    TransmittanceTableShape shape;
    shape.bands = band_count(static_cast<int>(wavelengths.size()));
    shape.width = quality.transmittance_width;
    shape.height = quality.transmittance_height;
    shape.samples = quality.transmittance_samples;
    uniforms_ =
        make_atmosphere_uniforms(params, wavelengths, xyz_weights, shape.width, shape.height);
    uniforms_.atmosphere.multiple_scattering_width = quality.multiple_scattering_width;
    uniforms_.atmosphere.multiple_scattering_height = quality.multiple_scattering_height;
    {
      GlStateScope scope(gl_, uniform_upload_state());
      upload_buffer(gl_, atmosphere_buffer_.get(), &uniforms_, sizeof uniforms_);
    }
    report.uniforms_uploaded = true;

    // The table, if what it is computed from changed.
    TransmittanceTableOptions table_options;
    table_options.width = shape.width;
    table_options.height = shape.height;
    table_options.samples = shape.samples;
    std::vector<double> key = transmittance_table_key(params, wavelengths, table_options);
    if (!table_ || table_->shape() != shape) {
      Result<TablePath> path = choose_table_path(gl_, options_.table_build);
      if (!path) return Error{path.message()};
      table_.reset();
      table_key_.clear();
      Result<TransmittanceTablePass> created =
          TransmittanceTablePass::create(gl_, bindings(), *path, shape);
      if (!created) return Error{created.message()};
      table_.emplace(std::move(created).value());
      report.program_built = true;
    }
    if (key.empty() || key != table_key_) {
      const auto begin = std::chrono::steady_clock::now();
      table_->build(atmosphere_buffer_.get());
      report.table_built = true;
      report.table_build_ms = milliseconds_since(begin);
      report.table_compute_shader = table_->path() == TablePath::kCompute;
      table_key_ = std::move(key);
    }
  }
  report.table_mu_size = table_->shape().width;
  report.table_r_size = table_->shape().height;
  report.bands = table_->shape().bands;
  report.wavelengths = static_cast<int>(colour.wavelengths_nm.size());
  return {};
}

Status GpuAtmosphere::update_multiple_scattering(const QualitySettings& quality,
                                                 RenderReport& report) {
  if (!table_)
    return Error{"atmosphere renderer: the multiple-scattering table needs the atmosphere"};
  MultipleScatteringShape shape;
  shape.bands = table_->shape().bands;
  shape.width = quality.multiple_scattering_width;
  shape.height = quality.multiple_scattering_height;
  shape.zenith_directions = quality.multiple_scattering_zenith_directions;
  shape.azimuth_directions = quality.multiple_scattering_azimuth_directions;
  shape.samples = quality.multiple_scattering_samples;
  shape.iterations = quality.multiple_scattering_iterations;
  shape.fog_medium = uniforms_.fog.mode == shader::kFogMedium;
  // The key: the block as the table reads it, then the transmittance table's
  // key (a new shape makes a new pass, whose key starts empty).
  shader::AtmosphereUniforms read = uniforms_;
  read.fog = shader::FogParameters{};
  if (shape.fog_medium) {
    read.fog.mode = shader::kFogMedium;
    read.fog.g = uniforms_.fog.g;
    read.fog.profile = uniforms_.fog.profile;
  }
  for (shader::BandColour& c : read.colours) c = shader::BandColour{};
  std::vector<unsigned char> key(sizeof read + table_key_.size() * sizeof(double));
  std::memcpy(key.data(), &read, sizeof read);
  std::memcpy(key.data() + sizeof read, table_key_.data(), table_key_.size() * sizeof(double));
  if (!multiple_scattering_ || multiple_scattering_->shape() != shape) {
    multiple_scattering_.reset();
    multiple_scattering_key_.clear();
    Result<MultipleScatteringPass> created = MultipleScatteringPass::create(gl_, bindings(), shape);
    if (!created) return Error{created.message()};
    multiple_scattering_.emplace(std::move(created).value());
    report.program_built = true;
  }
  if (key == multiple_scattering_key_) return {};
  const auto begin = std::chrono::steady_clock::now();
  multiple_scattering_->build(atmosphere_buffer_.get(), table_->texture(), sampler_.get());
  report.multiple_scattering_built = true;
  report.multiple_scattering_build_ms = milliseconds_since(begin);
  multiple_scattering_key_ = std::move(key);
  return {};
}

void GpuAtmosphere::upload_view(const shader::ViewParameters& view) const {
  GlStateScope scope(gl_, uniform_upload_state());
  upload_buffer(gl_, view_buffer_.get(), &view, sizeof view);
}

GlStateDeclaration GpuAtmosphere::uniform_upload_state() const {
  GlStateDeclaration upload;
  upload.uniform_binding_first = options_.uniform_buffer_binding;
  upload.uniform_binding_count = 2;
  return upload;
}

void GpuAtmosphere::bind() const {
  const auto unit = static_cast<GLuint>(options_.texture_unit);
  gl_.ActiveTexture(GL_TEXTURE0 + unit);
  gl_.BindTexture(GL_TEXTURE_2D_ARRAY, table_ ? table_->texture() : 0);
  gl_.BindSampler(unit, sampler_.get());
  const auto ms_unit = static_cast<GLuint>(bindings().multiple_scattering_unit());
  gl_.ActiveTexture(GL_TEXTURE0 + ms_unit);
  gl_.BindTexture(GL_TEXTURE_2D_ARRAY, multiple_scattering_ ? multiple_scattering_->texture() : 0);
  gl_.BindSampler(ms_unit, sampler_.get());
  const auto binding = static_cast<GLuint>(options_.uniform_buffer_binding);
  gl_.BindBufferBase(GL_UNIFORM_BUFFER, binding, atmosphere_buffer_.get());
  gl_.BindBufferBase(GL_UNIFORM_BUFFER, binding + 1, view_buffer_.get());
}

}  // namespace atmosphere::gl
