#include "gl/gpu_atmosphere.h"

#include <chrono>
#include <string>

#include "atmosphere/colour.h"
#include "atmosphere/rgb_weights.h"
#include "gl/core/gl_state.h"
#include "shader_uniforms.h"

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

Status GpuAtmosphere::upload_table(const TransmittanceTable& t) {
  GLint max_layers = 0;
  GLint max_size = 0;
  gl_.GetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
  gl_.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (t.layers > max_layers || t.width > max_size || t.height > max_size) {
    return Error{"atmosphere renderer: the transmittance table (" + std::to_string(t.width) + "x" +
                 std::to_string(t.height) + ", " + std::to_string(t.layers) +
                 " layers) exceeds this context's limits (GL_MAX_TEXTURE_SIZE " +
                 std::to_string(max_size) + ", GL_MAX_ARRAY_TEXTURE_LAYERS " +
                 std::to_string(max_layers) + ")"};
  }
  GlStateDeclaration upload;
  upload.texture_units = {options_.texture_unit};
  upload.unpack = true;
  GlStateScope scope(gl_, upload);
  set_default_unpack_state(gl_);
  if (!texture_) texture_ = make_texture(gl_);
  gl_.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + options_.texture_unit));
  gl_.BindTexture(GL_TEXTURE_2D_ARRAY, texture_.get());
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
  gl_.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, t.width, t.height, t.layers, 0, GL_RGBA,
                 GL_FLOAT, t.data.data());
  return check_gl_errors(gl_, "uploading the transmittance table");
}

Status GpuAtmosphere::update(const AtmosphereParams& params, const ColourSettings& colour,
                             const QualitySettings& quality, bool changed, RenderReport& report) {
  if (!atmosphere_buffer_) atmosphere_buffer_ = make_buffer(gl_);
  if (!view_buffer_) view_buffer_ = make_buffer(gl_);
  if (!sampler_) {
    sampler_ = make_sampler(gl_);
    gl_.SamplerParameteri(sampler_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.SamplerParameteri(sampler_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.SamplerParameteri(sampler_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.SamplerParameteri(sampler_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  if (changed || table_ == nullptr) {
    TransmittanceTableOptions table_options;
    table_options.width = quality.transmittance_width;
    table_options.height = quality.transmittance_height;
    table_options.samples = quality.transmittance_samples;
    Result<TransmittanceTableCache::Lookup> lookup =
        cache_.get(params, colour.wavelengths_nm, table_options);
    if (!lookup) return Error{lookup.message()};
    if (lookup->rebuilt) {
      report.table_built = true;
      report.table_build_ms = lookup->table->build_seconds * 1e3;
    }
    if (lookup->rebuilt || !texture_ || table_ != lookup->table) {
      const auto begin = std::chrono::steady_clock::now();
      if (Status s = upload_table(*lookup->table); !s) return s;
      report.table_uploaded = true;
      report.table_upload_ms = milliseconds_since(begin);
    }
    table_ = lookup->table;
    // The RGB mode's three samples get XYZ weights fitted to this atmosphere's
    // spectra; the spectral mode reconstructs its spectrum between the samples.
    const std::vector<glm::dvec3> xyz_weights =
        colour.mode == ColourMode::kRgb
            ? fit_sky_xyz_weights(params, colour.wavelengths_nm).xyz_weights
            : spectrum_to_xyz_weights(colour.wavelengths_nm);
    uniforms_ = make_atmosphere_uniforms(params, colour.wavelengths_nm, xyz_weights, table_->width,
                                         table_->height);
    GlStateScope scope(gl_, uniform_upload_state());
    upload_buffer(gl_, atmosphere_buffer_.get(), &uniforms_, sizeof uniforms_);
    report.uniforms_uploaded = true;
  }
  report.table_mu_size = table_->width;
  report.table_r_size = table_->height;
  report.bands = table_->layers;
  report.wavelengths = static_cast<int>(colour.wavelengths_nm.size());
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
  gl_.BindTexture(GL_TEXTURE_2D_ARRAY, texture_.get());
  gl_.BindSampler(unit, sampler_.get());
  const auto binding = static_cast<GLuint>(options_.uniform_buffer_binding);
  gl_.BindBufferBase(GL_UNIFORM_BUFFER, binding, atmosphere_buffer_.get());
  gl_.BindBufferBase(GL_UNIFORM_BUFFER, binding + 1, view_buffer_.get());
}

}  // namespace atmosphere::gl
