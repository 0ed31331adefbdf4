#include "gl/passes/colour_fit_pass.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <utility>

#include "atmosphere/colour.h"
#include "gl/core/gl_state.h"
#include "shader_types.h"
#include "shader_uniforms.h"

namespace atmosphere::gl {
namespace {

// Training rays per row of the textures: llvmpipe shades each 64 x 64 tile
// of a target on one thread, so the rays are laid out four tiles wide (880
// rays in 4 rows), for up to four threads.
constexpr int kRowTexels = 256;

// Draws the full-screen triangle over texels [first, first + count) of a
// target kRowTexels wide, in row order: up to three viewports (the rest of
// the first row, the whole rows, the start of the last).
void draw_texels(const GlApi& gl, int first, int count) {
  int next = first;
  const int end = first + count;
  while (next < end) {
    const int row = next / kRowTexels;
    const int column = next % kRowTexels;
    int width = std::min(kRowTexels - column, end - next);
    int rows = 1;
    if (column == 0 && end - next >= kRowTexels) {
      rows = (end - next) / kRowTexels;
      width = kRowTexels;
    }
    gl.Viewport(column, row, width, rows);
    draw_full_screen_triangle(gl);
    next += width * rows;
  }
}

// The fit's wavelengths padded to one band (the padding a copy of the first,
// weighted 0), as radiance_groups and MarchedSpectra pad them.
std::vector<double> padded_band(const std::vector<double>& wavelengths_nm) {
  std::vector<double> padded = wavelengths_nm;
  while (padded.size() < 4) padded.push_back(padded.front());
  return padded;
}

void upload_uniforms(const GlApi& gl, GLuint buffer, const void* data, std::size_t bytes) {
  gl.BindBuffer(GL_UNIFORM_BUFFER, buffer);
  gl.BufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_DRAW);
}

}  // namespace

bool ColourFitPass::handles(const std::vector<double>& wavelengths_nm,
                            const SkyColourFitOptions& options) {
  const int full_bands = band_count(static_cast<int>(options.reference_wavelengths_nm.size()));
  return !wavelengths_nm.empty() && wavelengths_nm.size() <= 3 && full_bands >= 1 &&
         full_bands + 1 <= shader::kMaxBands;
}

Result<ColourFitPass> ColourFitPass::create(const GlApi& gl, const PassBindings& bindings,
                                            TablePath path, const SkyColourFitOptions& options) {
  ColourFitPass pass;
  pass.gl_ = &gl;
  pass.bindings_ = bindings;
  pass.path_ = path;
  pass.options_ = options;
  pass.march_options_.view_samples = options.view_samples;
  pass.march_options_.table_width = options.table_width;
  pass.march_options_.table_height = options.table_height;
  pass.march_options_.table_samples = options.table_samples;
  pass.rays_ = sky_colour_training_rays(options);
  for (const SkyColourTrainingRay& ray : pass.rays_)
    (ray.sun_disk() ? pass.disk_rays_ : pass.sky_rays_) += 1;
  int next_sky = 0;
  int next_disk = pass.sky_rays_;
  for (const SkyColourTrainingRay& ray : pass.rays_) {
    pass.texel_of_ray_.push_back(ray.sun_disk() ? next_disk++ : next_sky++);
  }
  const int height = pass.rows();

  pass.ray_texture_ = make_texture(gl);
  pass.output_ = make_texture(gl);
  pass.vertex_array_ = make_vertex_array(gl);
  pass.sampler_ = make_linear_clamp_sampler(gl);
  for (int i = 0; i < 2; ++i) {
    pass.framebuffers_[i] = make_framebuffer(gl);
    pass.atmosphere_buffers_[i] = make_buffer(gl);
    pass.view_buffers_[i] = make_buffer(gl);
  }

  GlStateDeclaration declared;
  declared.texture_units = {bindings.texture_unit + 1};
  declared.framebuffers = true;
  declared.unpack = true;
  declared.uniform_binding_first = bindings.uniform_binding;
  declared.uniform_binding_count = 1;  // (the generic binding is what changes)
  GlStateScope scope(gl, declared);
  set_default_unpack_state(gl);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + bindings.texture_unit + 1));
  for (const GlName* texture : {&pass.ray_texture_, &pass.output_}) {
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, texture->get());
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, kRowTexels, height, 2, 0, GL_RGBA, GL_FLOAT,
                  nullptr);
  }
  for (int i = 0; i < 2; ++i) {
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, pass.framebuffers_[i].get());
    gl.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, pass.output_.get(), 0, i);
    const GLenum buffer = GL_COLOR_ATTACHMENT0;
    gl.DrawBuffers(1, &buffer);
    const GLenum status = gl.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      return Error{"atmosphere renderer: the colour fit's framebuffer is incomplete (status 0x" +
                   std::to_string(status) + ")"};
    }
  }
  // The two views: the sky rays (no sun disk) and the disk rays.
  for (int i = 0; i < 2; ++i) {
    shader::ViewParameters view{};
    view.view_samples = options.view_samples;
    view.shadow_samples = 1;
    view.ground = 1;
    view.sun_disk = i;
    upload_uniforms(gl, pass.view_buffers_[i].get(), &view, sizeof view);
  }
  if (Status s = check_gl_errors(gl, "creating the colour fit's pass"); !s) {
    return Error{s.message()};
  }
  return pass;
}

int ColourFitPass::rows() const {
  return std::max((sky_rays_ + disk_rays_ + kRowTexels - 1) / kRowTexels, 1);
}

Result<const ColourFitPass::Programs*> ColourFitPass::programs(bool fog_medium,
                                                               bool& built_program) {
  auto found = programs_.find(fog_medium);
  if (found != programs_.end()) return &found->second;
  const std::vector<std::pair<std::string, int>> samplers = {
      {"u_transmittance", bindings_.texture_unit}, {"u_training_rays", bindings_.texture_unit + 1}};
  Programs built;
  PassVariant variant;
  variant.fog_medium = fog_medium;
  variant.bands = 1 + band_count(static_cast<int>(options_.reference_wavelengths_nm.size()));
  Result<GlName> spectrum = build_pass_program(*gl_, "table.vert.glsl", "colour_fit.frag.glsl",
                                               variant.defines(), bindings_, samplers);
  if (!spectrum) return Error{spectrum.message()};
  variant.bands = 1;
  Result<GlName> samples = build_pass_program(*gl_, "table.vert.glsl", "colour_fit.frag.glsl",
                                              variant.defines(), bindings_, samplers);
  if (!samples) return Error{samples.message()};
  built.spectrum = std::move(spectrum).value();
  built.samples = std::move(samples).value();
  built_program = true;
  return &programs_.emplace(fog_medium, std::move(built)).first->second;
}

Result<SkyColourFit> ColourFitPass::fit(const AtmosphereParams& params,
                                        const std::vector<double>& wavelengths_nm,
                                        bool& built_program) {
  const auto begin = std::chrono::steady_clock::now();
  if (!handles(wavelengths_nm, options_)) {
    return Error{"atmosphere renderer: the GPU colour fit takes 1 to 3 wavelengths, not " +
                 std::to_string(wavelengths_nm.size())};
  }
  const GlApi& gl = *gl_;
  const bool fog_medium = params.fog && params.fog->mode == FogMode::kMedium;
  Result<const Programs*> programs = this->programs(fog_medium, built_program);
  if (!programs) return Error{programs.message()};

  // The two atmosphere blocks: the full spectrum's (band 0 the fit's band,
  // weighted 0, then the spectrum's bands with its XYZ weights) and the
  // samples' (the fit's band alone, unit weights); the table holds the first's
  // bands, so that layer 0 is the fit's band for both.
  const std::vector<double>& full = options_.reference_wavelengths_nm;
  const std::vector<shader::AtmosphereBand> fit_band =
      make_atmosphere_bands(params, padded_band(wavelengths_nm));
  const std::vector<shader::AtmosphereBand> full_bands = make_atmosphere_bands(params, full);
  const std::vector<glm::dvec3> full_weights = spectrum_to_xyz_weights(full);
  const int width = march_options_.table_width;
  const int height = march_options_.table_height;
  shader::AtmosphereUniforms spectrum{};
  spectrum.atmosphere =
      make_atmosphere_parameters(params, 1 + static_cast<int>(full_bands.size()), width, height);
  spectrum.fog = make_fog_parameters(params);
  spectrum.bands[0] = fit_band[0];
  std::copy(full_bands.begin(), full_bands.end(), spectrum.bands + 1);
  for (std::size_t i = 0; i < full.size(); ++i) {
    shader::BandColour& c = spectrum.colours[1 + i / 4];
    const auto lane = static_cast<glm::length_t>(i % 4);
    c.radiance_to_red[lane] = static_cast<float>(full_weights[i].x);
    c.radiance_to_green[lane] = static_cast<float>(full_weights[i].y);
    c.radiance_to_blue[lane] = static_cast<float>(full_weights[i].z);
  }
  shader::AtmosphereUniforms samples{};
  samples.atmosphere = make_atmosphere_parameters(params, 1, width, height);
  samples.fog = spectrum.fog;
  samples.bands[0] = fit_band[0];
  for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) {
    const auto lane = static_cast<glm::length_t>(i);
    (i == 0   ? samples.colours[0].radiance_to_red
     : i == 1 ? samples.colours[0].radiance_to_green
              : samples.colours[0].radiance_to_blue)[lane] = 1.0f;
  }

  const TransmittanceTableShape shape{1 + static_cast<int>(full_bands.size()), width, height,
                                      march_options_.table_samples};
  if (!table_ || table_->shape() != shape) {
    table_.reset();
    Result<TransmittanceTablePass> created =
        TransmittanceTablePass::create(gl, bindings_, path_, shape);
    if (!created) return Error{created.message()};
    table_.emplace(std::move(created).value());
  }

  const int rows = this->rows();
  GlStateDeclaration declared = full_screen_pass_state(
      bindings_, {bindings_.texture_unit, bindings_.texture_unit + 1}, false);
  declared.unpack = true;
  declared.pack = true;
  GlStateScope scope(gl, declared);
  upload_uniforms(gl, atmosphere_buffers_[0].get(), &spectrum, sizeof spectrum);
  upload_uniforms(gl, atmosphere_buffers_[1].get(), &samples, sizeof samples);
  table_->build(atmosphere_buffers_[0].get());

  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + bindings_.texture_unit + 1));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, ray_texture_.get());
  gl.BindSampler(static_cast<GLuint>(bindings_.texture_unit + 1), 0);
  if (ray_texture_bottom_radius_m_ != params.bottom_radius_m) {
    // The rays (padding texels repeat the first ray).
    std::vector<float> texels(static_cast<std::size_t>(kRowTexels * rows) * 8, 0.0f);
    for (std::size_t t = 0; t < rays_.size(); ++t) {
      const SkyColourTrainingRay& ray = rays_[t];
      const float view[4] = {static_cast<float>(ray.direction.x),
                             static_cast<float>(ray.direction.y),
                             static_cast<float>(ray.direction.z),
                             static_cast<float>(params.bottom_radius_m + ray.altitude_m)};
      const float sun[4] = {static_cast<float>(ray.sun.x), static_cast<float>(ray.sun.y),
                            static_cast<float>(ray.sun.z), static_cast<float>(ray.altitude_m)};
      const auto texel = static_cast<std::size_t>(texel_of_ray_[t]);
      std::copy(view, view + 4, texels.data() + 4 * texel);
      std::copy(sun, sun + 4,
                texels.data() + 4 * (static_cast<std::size_t>(kRowTexels * rows) + texel));
    }
    for (int used = 0; used < kRowTexels * rows; ++used) {
      const auto texel = static_cast<std::size_t>(used);
      if (texels[4 * texel + 3] != 0.0f) continue;
      for (std::size_t layer = 0; layer < 2; ++layer) {
        const std::size_t offset = layer * static_cast<std::size_t>(kRowTexels * rows) * 4;
        std::copy(texels.data() + offset, texels.data() + offset + 4,
                  texels.data() + offset + 4 * texel);
      }
    }
    set_default_unpack_state(gl);
    gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, kRowTexels, rows, 2, 0, GL_RGBA, GL_FLOAT,
                  texels.data());
    ray_texture_bottom_radius_m_ = params.bottom_radius_m;
  }
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + bindings_.texture_unit));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, table_->texture());
  gl.BindSampler(static_cast<GLuint>(bindings_.texture_unit), sampler_.get());

  const auto binding = static_cast<GLuint>(bindings_.uniform_binding);
  const GLuint programs_of_layer[2] = {(*programs)->spectrum.get(), (*programs)->samples.get()};
  for (int layer = 0; layer < 2; ++layer) {
    begin_full_screen_pass(gl, framebuffers_[layer].get(), {0, 0, kRowTexels, rows},
                           programs_of_layer[layer], vertex_array_.get());
    gl.BindBufferBase(GL_UNIFORM_BUFFER, binding, atmosphere_buffers_[layer].get());
    for (int disk = 0; disk < 2; ++disk) {
      gl.BindBufferBase(GL_UNIFORM_BUFFER, binding + 1, view_buffers_[disk].get());
      draw_texels(gl, disk == 0 ? 0 : sky_rays_, disk == 0 ? sky_rays_ : disk_rays_);
    }
  }

  // Read back (this waits for the GPU) and fit.
  std::vector<float> out(static_cast<std::size_t>(kRowTexels * rows) * 8, 0.0f);
  set_default_pack_state(gl);
  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + bindings_.texture_unit + 1));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, output_.get());
  gl.GetTexImage(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA, GL_FLOAT, out.data());
  if (Status s = check_gl_errors(gl, "the GPU colour fit"); !s) return Error{s.message()};
  const std::size_t layer_floats = static_cast<std::size_t>(kRowTexels * rows) * 4;
  spectra_.assign(rays_.size(), SkyColourTrainingSpectrum{});
  for (std::size_t t = 0; t < rays_.size(); ++t) {
    const float* xyz = out.data() + 4 * static_cast<std::size_t>(texel_of_ray_[t]);
    const float* l = xyz + layer_floats;
    spectra_[t].xyz = glm::dvec3(xyz[0], xyz[1], xyz[2]);
    for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) spectra_[t].samples.push_back(l[i]);
  }
  SkyColourFit fit = fit_sky_xyz_weights_to_spectra(rays_, spectra_, wavelengths_nm, options_);
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return fit;
}

}  // namespace atmosphere::gl
