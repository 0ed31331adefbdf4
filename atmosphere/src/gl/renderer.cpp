// SkyRenderer: the full-screen sky pass (shaders/sky.vert.glsl + sky.frag.glsl
// with shaders/atmosphere_functions.glsl), the transmittance table as a
// GL_TEXTURE_2D_ARRAY, and the bookkeeping that skips work nothing asked for.
#include "atmosphere/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>
#include <sstream>
#include <utility>

#include "atmosphere/reference.h"
#include "atmosphere/rgb_weights.h"
#include "atmosphere/shader_atmosphere.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/transmittance_table.h"
#include "atmosphere/units.h"
#include "gl/gl_api.h"
#include "gl/gl_program.h"
#include "gl/gl_state.h"

namespace atmosphere::embedded {
extern const char kSkyVertGlsl[];
extern const char kSkyFragGlsl[];
extern const char kAtmosphereFunctionsGlsl[];
}  // namespace atmosphere::embedded

namespace atmosphere {

// --- ColourSettings and RenderReport ----------------------------------------------

ColourSettings ColourSettings::rgb() {
  ColourSettings c;
  c.mode = ColourMode::kRgb;
  c.wavelengths_nm = rgb_wavelengths_nm();
  return c;
}

ColourSettings ColourSettings::spectral(int count) {
  ColourSettings c;
  c.mode = ColourMode::kSpectral;
  c.wavelengths_nm = uniform_wavelengths(count);
  return c;
}

std::string RenderReport::summary() const {
  std::ostringstream s;
  s << "table: ";
  if (table_built) {
    s << "rebuilt (" << table_mu_size << "x" << table_r_size << "x" << bands << ", "
      << table_build_ms << " ms) and uploaded";
  } else if (table_uploaded) {
    s << "uploaded";
  } else {
    s << "skipped (unchanged)";
  }
  s << "; program: " << (program_built ? "rebuilt" : "skipped");
  s << "; uniforms: " << (uniforms_uploaded ? "uploaded" : "skipped");
  s << "; sky pass: " << (drawn ? "drawn" : "not drawn");
  return s.str();
}

namespace {

// Linear sRGB weights of each wavelength: the CIE XYZ weights through the
// XYZ -> linear sRGB matrix, which is linear and so folds into the weights.
std::vector<glm::dvec3> rgb_weights(const std::vector<double>& wavelengths_nm) {
  std::vector<glm::dvec3> weights = spectrum_to_xyz_weights(wavelengths_nm);
  for (glm::dvec3& w : weights) w = xyz_to_linear_srgb(w);
  return weights;
}

Status check_colour(const ColourSettings& colour) {
  const auto& w = colour.wavelengths_nm;
  if (w.empty() || static_cast<int>(w.size()) > ColourSettings::kMaxWavelengths) {
    return Error{"atmosphere renderer: colour.wavelengths_nm has " + std::to_string(w.size()) +
                 " wavelengths; valid: 1.." + std::to_string(ColourSettings::kMaxWavelengths)};
  }
  for (size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i]) || w[i] < kMinWavelengthNm || w[i] > kMaxWavelengthNm) {
      return Error{"atmosphere renderer: colour.wavelengths_nm[" + std::to_string(i) +
                   "] = " + std::to_string(w[i]) + " nm is outside the valid range [360, 830]"};
    }
    for (size_t j = 0; j < i; ++j) {
      if (w[j] == w[i]) {
        return Error{"atmosphere renderer: colour.wavelengths_nm[" + std::to_string(i) + "] = " +
                     std::to_string(w[i]) + " nm repeats an earlier wavelength; they must differ"};
      }
    }
  }
  return {};
}

Status check_draw(const SkyView& view, const DrawTarget& target, const DrawOptions& options) {
  std::ostringstream error;
  const Camera& c = view.camera;
  if (c.width < 1 || c.height < 1) {
    error << "view.camera size " << c.width << "x" << c.height << " must be at least 1x1\n";
  }
  if (c.model == CameraModel::kPerspective && !(c.fov_rad > 0.0 && c.fov_rad < kPi)) {
    error << "view.camera.fov_rad = " << c.fov_rad << " is outside (0, pi)\n";
  }
  if (!(view.altitude_m >= 0.0) || !std::isfinite(view.altitude_m)) {
    error << "view.altitude_m = " << view.altitude_m << " must be finite and >= 0\n";
  }
  if (!(std::abs(view.sun_elevation_rad) <= 0.5 * kPi + 1e-12)) {
    error << "view.sun_elevation_rad = " << view.sun_elevation_rad << " is outside [-pi/2, pi/2]\n";
  }
  if (!std::isfinite(view.sun_azimuth_rad) || !std::isfinite(c.yaw_rad) ||
      !std::isfinite(c.pitch_rad)) {
    error << "view angles must be finite\n";
  }
  if (target.viewport.width < 1 || target.viewport.height < 1) {
    error << "target.viewport size " << target.viewport.width << "x" << target.viewport.height
          << " must be at least 1x1\n";
  }
  if (options.view_samples < 1 || options.view_samples > 1024) {
    error << "options.view_samples = " << options.view_samples << " is outside [1, 1024]\n";
  }
  if (options.shadow_samples < 1 || options.shadow_samples > 1024) {
    error << "options.shadow_samples = " << options.shadow_samples << " is outside [1, 1024]\n";
  }
  if (!std::isfinite(options.exposure) || options.exposure < 0.0) {
    error << "options.exposure = " << options.exposure << " must be finite and >= 0\n";
  }
  std::string text = error.str();
  if (text.empty()) return {};
  text.pop_back();
  return Error{"atmosphere renderer: " + text};
}

double milliseconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
      .count();
}

// Uniform locations of the sky program.
struct SkyUniforms {
  GLint weight_r = -1, weight_g = -1, weight_b = -1;
  GLint transmittance = -1;
  GLint camera_model = -1, image_size = -1, viewport = -1;
  GLint forward = -1, right = -1, up = -1, tan_half_fov = -1, yaw = -1;
  GLint camera_radius = -1, sun_direction = -1;
  GLint view_samples = -1, shadow_samples = -1, shadow_march = -1;
  GLint sun_disk = -1, ground = -1, output = -1, exposure = -1;
};

}  // namespace

// --- SkyRenderer --------------------------------------------------------------------

struct SkyRenderer::Impl {
  gl::GlApi gl;
  RendererOptions options;
  AtmosphereParams params = earth_preset();
  std::string params_key;  // params_to_json(params), to notice a change
  ColourSettings colour = ColourSettings::spectral();
  TransmittanceTableCache cache;

  bool atmosphere_dirty = true;  // the table may need a rebuild, uniforms an upload
  bool uniforms_dirty = true;

  GLuint program = 0;
  int program_bands = 0;
  SkyUniforms uniforms;
  GLuint vertex_array = 0;
  GLuint texture = 0;
  GLuint sampler = 0;
  const TransmittanceTable* table = nullptr;  // the cache's, as uploaded
  ShaderAtmosphere shader_atmosphere;
  std::vector<glm::vec4> weight_r, weight_g, weight_b;  // one per band

  RenderReport report;

  ~Impl() {
    if (program != 0) gl.DeleteProgram(program);
    if (vertex_array != 0) gl.DeleteVertexArrays(1, &vertex_array);
    if (texture != 0) gl.DeleteTextures(1, &texture);
    if (sampler != 0) gl.DeleteSamplers(1, &sampler);
  }

  int table_width() const {
    return options.table_mu_size > 0 ? options.table_mu_size : kDefaultTransmittanceWidth;
  }
  int table_height() const {
    return options.table_r_size > 0 ? options.table_r_size : kDefaultTransmittanceHeight;
  }

  Status build_program(int bands) {
    gl::ShaderSource vertex{"sky.vert.glsl", embedded::kSkyVertGlsl, {}, {}};
    gl::ShaderSource fragment{"sky.frag.glsl",
                              embedded::kSkyFragGlsl,
                              {"ATMOSPHERE_BANDS " + std::to_string(bands)},
                              {{"atmosphere_functions.glsl", embedded::kAtmosphereFunctionsGlsl}}};
    Result<GLuint> built = gl::build_program(gl, "sky", vertex, fragment);
    if (!built) return Error{built.message()};
    if (program != 0) gl.DeleteProgram(program);
    program = *built;
    program_bands = bands;
    auto loc = [&](const char* name) { return gl.GetUniformLocation(program, name); };
    SkyUniforms& u = uniforms;
    u.weight_r = loc("u_weight_r");
    u.weight_g = loc("u_weight_g");
    u.weight_b = loc("u_weight_b");
    u.transmittance = loc("u_transmittance");
    u.camera_model = loc("u_camera_model");
    u.image_size = loc("u_image_size");
    u.viewport = loc("u_viewport");
    u.forward = loc("u_forward");
    u.right = loc("u_right");
    u.up = loc("u_up");
    u.tan_half_fov = loc("u_tan_half_fov");
    u.yaw = loc("u_yaw");
    u.camera_radius = loc("u_camera_radius");
    u.sun_direction = loc("u_sun_direction");
    u.view_samples = loc("u_view_samples");
    u.shadow_samples = loc("u_shadow_samples");
    u.shadow_march = loc("u_shadow_march");
    u.sun_disk = loc("u_sun_disk");
    u.ground = loc("u_ground");
    u.output = loc("u_output");
    u.exposure = loc("u_exposure");
    report.program_built = true;
    uniforms_dirty = true;
    return {};
  }

  Status upload_table(const TransmittanceTable& t) {
    GLint max_layers = 0;
    GLint max_size = 0;
    gl.GetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
    gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (t.layers > max_layers || t.width > max_size || t.height > max_size) {
      return Error{"atmosphere renderer: the transmittance table (" + std::to_string(t.width) +
                   "x" + std::to_string(t.height) + ", " + std::to_string(t.layers) +
                   " layers) exceeds this context's limits (GL_MAX_TEXTURE_SIZE " +
                   std::to_string(max_size) + ", GL_MAX_ARRAY_TEXTURE_LAYERS " +
                   std::to_string(max_layers) + ")"};
    }
    const auto begin = std::chrono::steady_clock::now();
    gl::set_default_unpack_state(gl);
    if (texture == 0) gl.GenTextures(1, &texture);
    gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + options.texture_unit));
    gl.BindTexture(GL_TEXTURE_2D_ARRAY, texture);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
    gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, t.width, t.height, t.layers, 0, GL_RGBA,
                  GL_FLOAT, t.data.data());
    if (Status s = gl::check_gl_errors(gl, "uploading the transmittance table"); !s) return s;
    report.table_uploaded = true;
    report.table_upload_ms = milliseconds_since(begin);
    return {};
  }

  void upload_atmosphere_uniforms() {
    gl.UseProgram(program);
    const ShaderAtmosphere& a = shader_atmosphere;
    auto set_f = [&](const std::string& name, float v) {
      gl.Uniform1f(gl.GetUniformLocation(program, name.c_str()), v);
    };
    auto set_i = [&](const std::string& name, int v) {
      gl.Uniform1i(gl.GetUniformLocation(program, name.c_str()), v);
    };
    auto set_v4 = [&](const std::string& name, const glm::vec4& v) {
      gl.Uniform4f(gl.GetUniformLocation(program, name.c_str()), v.x, v.y, v.z, v.w);
    };
    auto set_profile = [&](const std::string& name, const ShaderDensityProfile& p) {
      set_i(name + ".type", p.type);
      set_f(name + ".scale_height", p.scale_height);
      set_f(name + ".center", p.center);
      set_f(name + ".half_width", p.half_width);
    };
    set_f("u_atmosphere.bottom_radius", a.bottom_radius);
    set_f("u_atmosphere.top_radius", a.top_radius);
    set_profile("u_atmosphere.rayleigh_density", a.rayleigh_density);
    set_profile("u_atmosphere.mie_density", a.mie_density);
    set_profile("u_atmosphere.ozone_density", a.ozone_density);
    set_i("u_atmosphere.mie_phase_model", a.mie_phase_model);
    set_f("u_atmosphere.mie_g", a.mie_g);
    set_f("u_atmosphere.sun_angular_radius", a.sun_angular_radius);
    set_i("u_atmosphere.transmittance_width", a.transmittance_width);
    set_i("u_atmosphere.transmittance_height", a.transmittance_height);
    for (size_t k = 0; k < a.bands.size(); ++k) {
      const std::string band = "u_bands[" + std::to_string(k) + "].";
      const ShaderBand& b = a.bands[k];
      set_v4(band + "rayleigh_scattering", b.rayleigh_scattering);
      set_v4(band + "mie_scattering", b.mie_scattering);
      set_v4(band + "mie_extinction", b.mie_extinction);
      set_v4(band + "ozone_absorption", b.ozone_absorption);
      set_v4(band + "solar_irradiance", b.solar_irradiance);
      set_v4(band + "ground_albedo", b.ground_albedo);
    }
    const auto count = static_cast<GLsizei>(weight_r.size());
    gl.Uniform4fv(uniforms.weight_r, count, &weight_r[0].x);
    gl.Uniform4fv(uniforms.weight_g, count, &weight_g[0].x);
    gl.Uniform4fv(uniforms.weight_b, count, &weight_b[0].x);
    gl.Uniform1i(uniforms.transmittance, options.texture_unit);
    report.uniforms_uploaded = true;
  }

  // Brings the program, table and uniforms up to date. The caller saved the GL
  // state.
  Status update() {
    const int bands = band_count(static_cast<int>(colour.wavelengths_nm.size()));
    if (program == 0 || program_bands != bands) {
      if (Status s = build_program(bands); !s) return s;
    }
    if (vertex_array == 0) gl.GenVertexArrays(1, &vertex_array);
    if (sampler == 0) {
      gl.GenSamplers(1, &sampler);
      gl.SamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl.SamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl.SamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl.SamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    if (atmosphere_dirty) {
      TransmittanceTableOptions table_options;
      table_options.width = table_width();
      table_options.height = table_height();
      Result<TransmittanceTableCache::Lookup> lookup =
          cache.get(params, colour.wavelengths_nm, table_options);
      if (!lookup) return Error{lookup.message()};
      if (lookup->rebuilt) {
        report.table_built = true;
        report.table_build_ms = lookup->table->build_seconds * 1e3;
      }
      if (lookup->rebuilt || texture == 0 || table != lookup->table) {
        if (Status s = upload_table(*lookup->table); !s) return s;
      }
      table = lookup->table;
      shader_atmosphere =
          make_shader_atmosphere(params, colour.wavelengths_nm, table->width, table->height);
      // The RGB mode's three samples: weights fitted to this atmosphere's spectra.
      const std::vector<glm::dvec3> w =
          colour.mode == ColourMode::kRgb
              ? fitted_linear_srgb_weights(params, colour.wavelengths_nm)
              : rgb_weights(colour.wavelengths_nm);
      weight_r.assign(static_cast<size_t>(bands), glm::vec4(0.0f));
      weight_g = weight_r;
      weight_b = weight_r;
      for (size_t i = 0; i < w.size(); ++i) {
        const auto lane = static_cast<glm::length_t>(i % 4);
        weight_r[i / 4][lane] = static_cast<float>(w[i].x);
        weight_g[i / 4][lane] = static_cast<float>(w[i].y);
        weight_b[i / 4][lane] = static_cast<float>(w[i].z);
      }
      atmosphere_dirty = false;
      uniforms_dirty = true;
    }
    if (uniforms_dirty) {
      upload_atmosphere_uniforms();
      uniforms_dirty = false;
    }
    report.table_mu_size = table->width;
    report.table_r_size = table->height;
    report.bands = table->layers;
    report.wavelengths = static_cast<int>(colour.wavelengths_nm.size());
    return {};
  }

  void begin_report() {
    const RenderReport previous = report;
    report = RenderReport{};
    report.table_build_ms = previous.table_build_ms;
    report.table_upload_ms = previous.table_upload_ms;
    report.table_mu_size = previous.table_mu_size;
    report.table_r_size = previous.table_r_size;
    report.bands = previous.bands;
    report.wavelengths = previous.wavelengths;
  }
};

SkyRenderer::SkyRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SkyRenderer::SkyRenderer(SkyRenderer&&) noexcept = default;
SkyRenderer& SkyRenderer::operator=(SkyRenderer&&) noexcept = default;
SkyRenderer::~SkyRenderer() = default;

Result<SkyRenderer> SkyRenderer::create(const GlProcLoader& loader,
                                        const RendererOptions& options) {
  Result<gl::GlApi> api = gl::GlApi::load(loader, "atmosphere renderer");
  if (!api) return Error{api.message()};
  GLint units = 0;
  api->GetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &units);
  if (options.texture_unit < 0 || options.texture_unit >= units) {
    return Error{
        "atmosphere renderer: options.texture_unit = " + std::to_string(options.texture_unit) +
        " is outside this context's 0.." + std::to_string(units - 1)};
  }
  if (options.table_mu_size < 0 || options.table_mu_size == 1 || options.table_r_size < 0 ||
      options.table_r_size == 1) {
    return Error{
        "atmosphere renderer: options.table_mu_size / table_r_size must be 0 (the "
        "default) or >= 2"};
  }
  auto impl = std::make_unique<Impl>();
  impl->gl = *api;
  impl->options = options;
  impl->params_key = params_to_json(impl->params);
  return SkyRenderer(std::move(impl));
}

Status SkyRenderer::set_atmosphere(const AtmosphereParams& params) {
  Impl& m = *impl_;
  m.begin_report();
  if (Status s = validate(params); !s) {
    return Error{"atmosphere renderer: invalid parameters:\n" + s.message()};
  }
  std::string key = params_to_json(params);
  if (key == m.params_key) return {};
  m.params = params;
  m.params_key = std::move(key);
  m.atmosphere_dirty = true;
  m.report.params_changed = true;
  return {};
}

Status SkyRenderer::set_colour(const ColourSettings& colour) {
  Impl& m = *impl_;
  m.begin_report();
  if (Status s = check_colour(colour); !s) return s;
  if (colour.wavelengths_nm == m.colour.wavelengths_nm && colour.mode == m.colour.mode) return {};
  m.colour = colour;
  m.atmosphere_dirty = true;
  m.report.params_changed = true;
  return {};
}

Status SkyRenderer::prepare() {
  Impl& m = *impl_;
  m.begin_report();
  gl::SavedGlState saved(m.gl, m.options.texture_unit);
  return m.update();
}

Status SkyRenderer::draw(const SkyView& view, const DrawTarget& target,
                         const DrawOptions& options) {
  Impl& m = *impl_;
  m.begin_report();
  if (Status s = check_draw(view, target, options); !s) return s;
  const gl::GlApi& gl = m.gl;
  gl::SavedGlState saved(gl, m.options.texture_unit);
  if (Status s = m.update(); !s) return s;

  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
  gl.Viewport(target.viewport.x, target.viewport.y, target.viewport.width, target.viewport.height);
  for (GLenum capability : gl::kTouchedCapabilities) gl.Disable(capability);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.UseProgram(m.program);

  const SkyUniforms& u = m.uniforms;
  const Camera& c = view.camera;
  const int model = c.model == CameraModel::kPerspective ? 0
                    : c.model == CameraModel::kFisheye   ? 1
                                                         : 2;
  gl.Uniform1i(u.camera_model, model);
  gl.Uniform2f(u.image_size, static_cast<float>(c.width), static_cast<float>(c.height));
  gl.Uniform4f(u.viewport, static_cast<float>(target.viewport.x),
               static_cast<float>(target.viewport.y), static_cast<float>(target.viewport.width),
               static_cast<float>(target.viewport.height));
  // The perspective frame, as camera.cpp builds it (in double, then rounded).
  const glm::dvec3 forward = direction_from_angles(c.pitch_rad, c.yaw_rad);
  const glm::dvec3 right(std::sin(c.yaw_rad), -std::cos(c.yaw_rad), 0.0);
  const glm::dvec3 up = glm::cross(right, forward);
  gl.Uniform3f(u.forward, static_cast<float>(forward.x), static_cast<float>(forward.y),
               static_cast<float>(forward.z));
  gl.Uniform3f(u.right, static_cast<float>(right.x), static_cast<float>(right.y),
               static_cast<float>(right.z));
  gl.Uniform3f(u.up, static_cast<float>(up.x), static_cast<float>(up.y), static_cast<float>(up.z));
  gl.Uniform1f(u.tan_half_fov, static_cast<float>(std::tan(0.5 * c.fov_rad)));
  gl.Uniform1f(u.yaw, static_cast<float>(c.yaw_rad));
  const glm::dvec3 position = camera_position(m.params.bottom_radius_m, view);
  const glm::dvec3 sun = sun_direction(view);
  gl.Uniform1f(u.camera_radius, static_cast<float>(position.z));
  gl.Uniform3f(u.sun_direction, static_cast<float>(sun.x), static_cast<float>(sun.y),
               static_cast<float>(sun.z));
  gl.Uniform1i(u.view_samples, options.view_samples);
  gl.Uniform1i(u.shadow_samples, options.shadow_samples);
  gl.Uniform1i(u.shadow_march, options.shadow == ShadowMode::kShadowMarch ? 1 : 0);
  gl.Uniform1i(u.sun_disk, options.sun_disk ? 1 : 0);
  gl.Uniform1i(u.ground, options.ground ? 1 : 0);
  const int output = options.output == OutputMode::kLinear           ? 0
                     : options.output == OutputMode::kToneMappedSrgb ? 1
                                                                     : 2;
  gl.Uniform1i(u.output, output);
  gl.Uniform1f(u.exposure, static_cast<float>(options.exposure));

  gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + m.options.texture_unit));
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, m.texture);
  gl.BindSampler(static_cast<GLuint>(m.options.texture_unit), m.sampler);
  gl.BindVertexArray(m.vertex_array);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  m.report.drawn = true;
  return {};
}

const RenderReport& SkyRenderer::last_report() const { return impl_->report; }
const AtmosphereParams& SkyRenderer::atmosphere() const { return impl_->params; }
const ColourSettings& SkyRenderer::colour() const { return impl_->colour; }
std::string SkyRenderer::gl_description() const {
  return impl_->gl.version_string + ", " + impl_->gl.renderer_string;
}

}  // namespace atmosphere
