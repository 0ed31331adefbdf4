// SkyRenderer: the public face of the gl layer. It validates what it is given,
// keeps the parameters and the report, and runs the pieces: the GPU
// atmosphere (gpu_atmosphere.h: the table and the uniform buffers) and the
// passes (passes/: sky, composite), each built when first needed.
#include "atmosphere/renderer.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "atmosphere/spectrum.h"
#include "atmosphere/units.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/gpu_atmosphere.h"
#include "gl/passes/composite_pass.h"
#include "gl/passes/sky_pass.h"
#include "shader_uniforms.h"
#include "view_uniforms.h"

namespace atmosphere {

// --- ColourSettings and RenderReport ----------------------------------------------

std::vector<double> rgb_wavelengths_nm() { return {680.0, 550.0, 440.0}; }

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
  s << "; composite: " << (composited ? "drawn" : "not drawn");
  return s.str();
}

namespace {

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

// Collects problems, one per line.
class Problems {
 public:
  std::ostringstream& add() { return text_; }
  Status status() const {
    std::string text = text_.str();
    if (text.empty()) return {};
    text.pop_back();
    return Error{"atmosphere renderer: " + text};
  }

 private:
  std::ostringstream text_;
};

void check_viewport(Problems& p, const Viewport& viewport) {
  if (viewport.width < 1 || viewport.height < 1) {
    p.add() << "target.viewport size " << viewport.width << "x" << viewport.height
            << " must be at least 1x1\n";
  }
}

void check_quadrature(Problems& p, const char* what, int view_samples, int shadow_samples) {
  if (view_samples < 1 || view_samples > 1024) {
    p.add() << what << ".view_samples = " << view_samples << " is outside [1, 1024]\n";
  }
  if (shadow_samples < 1 || shadow_samples > 1024) {
    p.add() << what << ".shadow_samples = " << shadow_samples << " is outside [1, 1024]\n";
  }
}

void check_sky_view(Problems& p, const SkyView& view) {
  const Camera& c = view.camera;
  if (c.width < 1 || c.height < 1) {
    p.add() << "view.camera size " << c.width << "x" << c.height << " must be at least 1x1\n";
  }
  if (c.model == CameraModel::kPerspective && !(c.fov_rad > 0.0 && c.fov_rad < kPi)) {
    p.add() << "view.camera.fov_rad = " << c.fov_rad << " is outside (0, pi)\n";
  }
  if (!(view.altitude_m >= 0.0) || !std::isfinite(view.altitude_m)) {
    p.add() << "view.altitude_m = " << view.altitude_m << " must be finite and >= 0\n";
  }
  if (!(std::abs(view.sun_elevation_rad) <= 0.5 * kPi + 1e-12)) {
    p.add() << "view.sun_elevation_rad = " << view.sun_elevation_rad
            << " is outside [-pi/2, pi/2]\n";
  }
  if (!std::isfinite(view.sun_azimuth_rad) || !std::isfinite(c.yaw_rad) ||
      !std::isfinite(c.pitch_rad)) {
    p.add() << "view angles must be finite\n";
  }
}

void check_scene_view(Problems& p, const SceneView& view, double bottom_radius_m) {
  if (Status s = validate(view, bottom_radius_m); !s) p.add() << s.message() << "\n";
}

void check_draw_options(Problems& p, const DrawOptions& options) {
  check_quadrature(p, "options", options.view_samples, options.shadow_samples);
  if (!std::isfinite(options.exposure) || options.exposure < 0.0) {
    p.add() << "options.exposure = " << options.exposure << " must be finite and >= 0\n";
  }
}

void check_composite_target(Problems& p, const CompositeTarget& target) {
  check_viewport(p, target.viewport);
  if (target.scene_texture == 0) {
    p.add() << "target.scene_texture is 0; give the scene's depth or distance texture\n";
  }
}

ViewportRect rect_of(const Viewport& v) { return {v.x, v.y, v.width, v.height}; }

int shader_output(OutputMode mode) {
  switch (mode) {
    case OutputMode::kLinear:
      return shader::kOutputLinear;
    case OutputMode::kToneMappedSrgb:
      return shader::kOutputToneMappedSrgb;
    case OutputMode::kViewDirection:
      return shader::kOutputViewDirection;
  }
  return shader::kOutputLinear;
}

void set_draw_options(shader::ViewParameters& v, const DrawOptions& options) {
  v.view_samples = options.view_samples;
  v.shadow_samples = options.shadow_samples;
  v.shadow_march = options.shadow == ShadowMode::kShadowMarch ? 1 : 0;
  v.sun_disk = options.sun_disk ? 1 : 0;
  v.ground = options.ground ? 1 : 0;
  v.output_mode = shader_output(options.output);
  v.exposure = static_cast<float>(options.exposure);
}

void set_composite_options(shader::ViewParameters& v, const CompositeOptions& options,
                           SceneDepth scene, DepthConvention depth) {
  v.view_samples = options.view_samples;
  v.shadow_samples = options.shadow_samples;
  v.shadow_march = options.shadow == ShadowMode::kShadowMarch ? 1 : 0;
  v.output_mode = shader::kOutputLinear;
  v.aerial_perspective = options.aerial_perspective ? 1 : 0;
  v.scene_depth = scene == SceneDepth::kDistanceTexture  ? shader::kSceneDistance
                  : depth == DepthConvention::kReversedZ ? shader::kSceneDepthReversed
                                                         : shader::kSceneDepthStandard;
}

}  // namespace

struct SkyRenderer::Impl {
  gl::GlApi gl;
  RendererOptions options;
  AtmosphereParams params = earth_preset();
  std::string params_key;
  ColourSettings colour = ColourSettings::spectral();
  bool changed = true;  // parameters or colour differ from what the GPU has
  std::unique_ptr<gl::GpuAtmosphere> atmosphere;
  gl::GlName vertex_array;
  std::optional<gl::SkyPass> sky;
  std::optional<gl::CompositePass> composite;
  RenderReport report;

  gl::PassBindings bindings() const {
    return {options.texture_unit, options.uniform_buffer_binding};
  }

  // Brings the GPU atmosphere up to date, and builds the sky pass (and, with
  // `composite_pass`, the composite) if it does not exist yet.
  // Both are built for the colour's number of bands and the kind of fog (and
  // the composite for whether it marches), and rebuilt when one changes.
  Status update(bool composite_pass, bool aerial_perspective = true) {
    if (!atmosphere) atmosphere = std::make_unique<gl::GpuAtmosphere>(gl, options);
    if (!vertex_array) vertex_array = gl::make_vertex_array(gl);
    gl::PassVariant variant;
    variant.bands = band_count(static_cast<int>(colour.wavelengths_nm.size()));
    variant.fog_medium = params.fog && params.fog->mode == FogMode::kMedium;
    if (!sky || sky->variant() != variant) {
      Result<gl::SkyPass> built = gl::SkyPass::create(gl, bindings(), variant);
      if (!built) return Error{built.message()};
      sky.reset();
      sky.emplace(std::move(built).value());
      report.program_built = true;
    }
    gl::PassVariant composite_variant = variant;
    composite_variant.aerial_perspective = aerial_perspective;
    if (composite_pass && composite && composite->variant() != composite_variant) {
      composite.reset();
    }
    if (composite_pass && !composite) {
      Result<gl::CompositePass> built =
          gl::CompositePass::create(gl, bindings(), composite_variant);
      if (!built) return Error{built.message()};
      composite.emplace(std::move(built).value());
      report.program_built = true;
    }
    if (Status s = atmosphere->update(params, colour, changed, report); !s) return s;
    changed = false;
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

  Status draw_sky(const shader::ViewParameters& view, const DrawTarget& target, GLenum depth_func) {
    if (Status s = update(false); !s) return s;
    atmosphere->upload_view(view);
    sky->draw(*atmosphere, vertex_array.get(), target, depth_func);
    report.drawn = true;
    return {};
  }

  Status draw_composite(const shader::ViewParameters& view, const CompositeTarget& target) {
    if (Status s = update(true, view.aerial_perspective != 0); !s) return s;
    atmosphere->upload_view(view);
    if (Status s = composite->draw(*atmosphere, vertex_array.get(), target); !s) return s;
    report.composited = true;
    return {};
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
  // The renderer uses the option's texture unit (binding point) and the next.
  auto check_pair = [&](const char* field, int value, GLenum limit, const char* what) -> Status {
    GLint count = 0;
    api->GetIntegerv(limit, &count);
    if (value >= 0 && value + 1 < count) return {};
    return Error{"atmosphere renderer: options." + std::string(field) + " = " +
                 std::to_string(value) + " is outside this context's 0.." +
                 std::to_string(count - 2) + " (the renderer uses that " + what + " and the next)"};
  };
  if (Status s = check_pair("texture_unit", options.texture_unit,
                            GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, "unit");
      !s) {
    return Error{s.message()};
  }
  if (Status s = check_pair("uniform_buffer_binding", options.uniform_buffer_binding,
                            GL_MAX_UNIFORM_BUFFER_BINDINGS, "binding");
      !s) {
    return Error{s.message()};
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
  m.changed = true;
  m.report.params_changed = true;
  return {};
}

Status SkyRenderer::set_colour(const ColourSettings& colour) {
  Impl& m = *impl_;
  m.begin_report();
  if (Status s = check_colour(colour); !s) return s;
  if (colour.wavelengths_nm == m.colour.wavelengths_nm && colour.mode == m.colour.mode) return {};
  m.colour = colour;
  m.changed = true;
  m.report.params_changed = true;
  return {};
}

Status SkyRenderer::prepare() {
  Impl& m = *impl_;
  m.begin_report();
  return m.update(false);
}

Status SkyRenderer::draw(const SkyView& view, const DrawTarget& target,
                         const DrawOptions& options) {
  Impl& m = *impl_;
  m.begin_report();
  Problems problems;
  check_sky_view(problems, view);
  check_viewport(problems, target.viewport);
  check_draw_options(problems, options);
  if (Status s = problems.status(); !s) return s;
  shader::ViewParameters v =
      make_view_parameters(m.params.bottom_radius_m, view, rect_of(target.viewport));
  set_draw_options(v, options);
  return m.draw_sky(v, target, 0);
}

Status SkyRenderer::draw(const SceneView& view, const DrawTarget& target,
                         const DrawOptions& options) {
  Impl& m = *impl_;
  m.begin_report();
  Problems problems;
  check_scene_view(problems, view, m.params.bottom_radius_m);
  check_viewport(problems, target.viewport);
  check_draw_options(problems, options);
  if (Status s = problems.status(); !s) return s;
  shader::ViewParameters v =
      make_view_parameters(m.params.bottom_radius_m, view, rect_of(target.viewport));
  set_draw_options(v, options);
  return m.draw_sky(v, target, view.depth == DepthConvention::kReversedZ ? GL_GEQUAL : GL_LEQUAL);
}

Status SkyRenderer::composite(const SceneView& view, const CompositeTarget& target,
                              const CompositeOptions& options) {
  Impl& m = *impl_;
  m.begin_report();
  Problems problems;
  check_scene_view(problems, view, m.params.bottom_radius_m);
  check_composite_target(problems, target);
  check_quadrature(problems, "options", options.view_samples, options.shadow_samples);
  if (Status s = problems.status(); !s) return s;
  shader::ViewParameters v =
      make_view_parameters(m.params.bottom_radius_m, view, rect_of(target.viewport));
  set_composite_options(v, options, target.scene, view.depth);
  return m.draw_composite(v, target);
}

Status SkyRenderer::composite(const SkyView& view, const CompositeTarget& target,
                              const CompositeOptions& options) {
  Impl& m = *impl_;
  m.begin_report();
  Problems problems;
  check_sky_view(problems, view);
  check_composite_target(problems, target);
  check_quadrature(problems, "options", options.view_samples, options.shadow_samples);
  if (target.scene != SceneDepth::kDistanceTexture) {
    problems.add() << "target.scene must be SceneDepth::kDistanceTexture for a SkyView (its "
                      "cameras have no projection to decode a depth buffer with)\n";
  }
  if (Status s = problems.status(); !s) return s;
  shader::ViewParameters v =
      make_view_parameters(m.params.bottom_radius_m, view, rect_of(target.viewport));
  set_composite_options(v, options, target.scene, DepthConvention::kStandard);
  return m.draw_composite(v, target);
}

const RenderReport& SkyRenderer::last_report() const { return impl_->report; }
const AtmosphereParams& SkyRenderer::atmosphere() const { return impl_->params; }
const ColourSettings& SkyRenderer::colour() const { return impl_->colour; }
std::string SkyRenderer::gl_description() const {
  return impl_->gl.version_string + ", " + impl_->gl.renderer_string;
}

}  // namespace atmosphere
