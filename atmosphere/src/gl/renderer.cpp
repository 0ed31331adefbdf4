// SkyRenderer: the public face of the gl layer. It validates what it is given,
// keeps the parameters and the report, and runs the pieces: the GPU
// atmosphere (gpu_atmosphere.h: the table and the uniform buffers) and the
// passes (passes/: sky, composite), each built when first needed.
#include "atmosphere/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "atmosphere/envelope.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/units.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/gpu_atmosphere.h"
#include "gl/passes/aerial_volume_pass.h"
#include "gl/passes/composite_pass.h"
#include "gl/passes/sky_pass.h"
#include "gl/passes/sky_view_pass.h"
#include "gl/passes/transmittance_table_pass.h"
#include "shader_uniforms.h"
#include "sun_disk.h"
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
    s << "rebuilt on the GPU (" << table_mu_size << "x" << table_r_size << "x" << bands << ", "
      << (table_compute_shader ? "compute" : "fragment") << " shaders)";
  } else {
    s << "skipped (unchanged)";
  }
  if (multiple_scattering_built) {
    s << "; multiple-scattering table: rebuilt (" << multiple_scattering_build_ms << " ms)";
  }
  if (colour_fit_built) s << "; colour fit: rebuilt (" << colour_fit_ms << " ms)";
  s << "; program: " << (program_built ? "rebuilt" : "skipped");
  s << "; uniforms: " << (uniforms_uploaded ? "uploaded" : "skipped");
  s << "; sky pass: " << (drawn ? "drawn" : "not drawn");
  s << "; composite: "
    << (composited          ? "drawn"
        : composite_skipped ? "skipped (no effect)"
                            : "not drawn");
  if (drawn) {
    s << "; sky: " << (sky_view_used ? "sky-view table" : "march");
    if (sky_view_used) s << (sky_view_built ? " (rebuilt)" : " (reused)");
  }
  if (composited) {
    s << "; aerial perspective: " << (aerial_volume_used ? "volume" : "per pixel");
    if (aerial_volume_used) s << (aerial_volume_built ? " (rebuilt)" : " (reused)");
  }
  if (drawn) s << "; sky program: " << sky_variant;
  if (composited) s << "; composite program: " << composite_variant;
  return s.str();
}

namespace {

// Where the sky pass leaves the sky-view table for the march (uses_sky_view),
// from atmosphere-compare's p99 errors of the default table (spectral, 24
// wavelengths; the target is 3 %):
//  - the camera's highest altitude, as a fraction of the atmosphere's thickness:
//    the table's horizon rows grow too coarse for the limb as the camera climbs;
//    in the earth preset's 60 km, p99 0.6 % at 20 km, 1.5 % at 40 km, 3.1 % at
//    50 km, 4.8 % at 59 km (the march 0.17 %);
//  - the sun's elevation above the camera's horizon (rad): p99 at this margin
//    0.6 % from the ground, 1.0 % from 1 km, 2.8 % from 10 km, 1.8 % from 30 km;
//    below the horizon 8-20 %.
constexpr double kSkyViewMaxAltitudeFraction = 2.0 / 3.0;
constexpr double kSkyViewSunMargin_rad = radians(0.5);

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
  // Below the ground is an error (not a clamp), and so is beyond the envelope.
  if (!(view.altitude_m >= envelope::kMinCameraAltitudeM &&
        view.altitude_m <= envelope::kMaxCameraAltitudeM)) {
    p.add() << "view.altitude_m = " << view.altitude_m << " is outside ["
            << envelope::kMinCameraAltitudeM << ", " << envelope::kMaxCameraAltitudeM
            << "] m (the ground to the envelope's highest camera, envelope.h)\n";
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
  v.multiple_scattering = options.multiple_scattering ? 1 : 0;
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
  v.multiple_scattering = options.multiple_scattering ? 1 : 0;
  v.scene_depth = scene == SceneDepth::kDistanceTexture  ? shader::kSceneDistance
                  : depth == DepthConvention::kReversedZ ? shader::kSceneDepthReversed
                                                         : shader::kSceneDepthStandard;
}

// The atmosphere block without its GL fog mode (mode, distance, start, end,
// density, colour), which the tables do not depend on.
shader::AtmosphereUniforms without_gl_fog(shader::AtmosphereUniforms u) {
  shader::FogParameters& fog = u.fog;
  if (fog.mode != shader::kFogMedium) fog.mode = shader::kFogNone;
  fog.distance = 0;
  fog.start = 0.0f;
  fog.end = 0.0f;
  fog.density = 0.0f;
  fog.colour = glm::vec4(0.0f);
  return u;
}

}  // namespace

struct SkyRenderer::Impl {
  gl::GlApi gl;
  RendererOptions options;
  AtmosphereParams params = earth_preset();
  std::string params_key;
  ColourSettings colour = ColourSettings::spectral();
  QualitySettings quality;
  bool changed = true;  // parameters, colour or quality differ from what the GPU has
  // Counts the changes of what the sky-view table and the aerial-perspective
  // volume depend on in the atmosphere block (all of it but the GL fog modes,
  // which act on scene points in the composite only): a table built from an
  // older version is out of date.
  std::uint64_t atmosphere_version = 0;
  shader::AtmosphereUniforms lit_uniforms{};  // the block at that version, without_gl_fog
  std::unique_ptr<gl::GpuAtmosphere> atmosphere;
  gl::GlName vertex_array;
  std::optional<gl::SkyPass> sky;
  std::optional<gl::CompositePass> composite;
  std::optional<gl::SkyViewTable> sky_view;
  std::optional<gl::AerialVolume> aerial_volume;
  // The bytes of the view block the volume was last built for and the
  // atmosphere block's version: a composite with the same skips the build.
  std::vector<unsigned char> aerial_volume_key;
  // What the sky-view table was last built for (its camera altitude, the sun's
  // zenith cosine, the ground, the atmosphere block): a draw with the same skips
  // the build.
  struct SkyViewKey {
    float r = -1.0f;
    float h = 0.0f;
    float mu_s = 2.0f;
    int ground = -1;
    std::uint64_t atmosphere_version = 0;
    bool operator==(const SkyViewKey& o) const {
      return r == o.r && h == o.h && mu_s == o.mu_s && ground == o.ground &&
             atmosphere_version == o.atmosphere_version;
    }
  };
  SkyViewKey sky_view_key;
  SunDiskFit sun_disk;  // for sky_view_key
  RenderReport report;

  gl::PassBindings bindings() const {
    return {options.texture_unit, options.uniform_buffer_binding};
  }

  // Brings the GPU atmosphere up to date, and builds the sky pass (and, with
  // `composite_pass`, the composite) if it does not exist yet.
  gl::PassVariant base_variant(const shader::ViewParameters& v) const {
    gl::PassVariant variant;
    variant.multiple_scattering = v.multiple_scattering != 0;
    variant.bands = band_count(static_cast<int>(colour.wavelengths_nm.size()));
    variant.rayleigh = params.rayleigh.has_value();
    variant.mie = params.mie.has_value();
    variant.ozone = params.ozone.has_value();
    variant.fog_medium = params.fog && params.fog->mode == FogMode::kMedium;
    return variant;
  }

  // Brings the GPU atmosphere (the transmittance table and the atmosphere
  // block, and the multiple-scattering table for a view `v` that asks for it)
  // up to date.
  Status update_atmosphere(const shader::ViewParameters* v = nullptr) {
    if (!atmosphere) atmosphere = std::make_unique<gl::GpuAtmosphere>(gl, options);
    if (!vertex_array) vertex_array = gl::make_vertex_array(gl);
    if (Status s = atmosphere->update(params, colour, quality, changed, report); !s) return s;
    if (v != nullptr && v->multiple_scattering != 0) {
      if (Status s = atmosphere->update_multiple_scattering(quality, report); !s) return s;
    }
    if (report.uniforms_uploaded) {
      shader::AtmosphereUniforms lit = without_gl_fog(atmosphere->uniforms());
      if (std::memcmp(&lit, &lit_uniforms, sizeof lit) != 0) {
        lit_uniforms = lit;
        ++atmosphere_version;
      }
    }
    changed = false;
    return {};
  }

  // The sky pass and the composite are built for a variant (the colour's
  // number of bands, the kind of fog, the camera model, and what each looks
  // up), and rebuilt when it changes.
  template <typename Pass>
  Status ensure_pass(std::optional<Pass>& pass, const gl::PassVariant& variant) {
    if (pass && pass->variant() == variant) return {};
    pass.reset();
    Result<Pass> built = Pass::create(gl, bindings(), variant);
    if (!built) return Error{built.message()};
    pass.emplace(std::move(built).value());
    report.program_built = true;
    return {};
  }

  // The cosine of the sun's zenith angle at the camera of view `v`.
  static double sun_zenith_cosine(const shader::ViewParameters& v) {
    const glm::dvec3 zenith = glm::normalize(glm::dvec3(v.camera));
    return glm::clamp(glm::dot(zenith, glm::dvec3(v.sun_direction)), -1.0, 1.0);
  }

  // Whether the sky of view `v` is looked up in the sky-view table: the quality
  // asks for it, the sunlight comes from the transmittance table (the shadow
  // march is a comparison mode of the march), the camera is in the atmosphere
  // and in the lower kSkyViewMaxAltitudeFraction of it, and the sun is above the
  // camera's horizon by kSkyViewSunMargin_rad (below it the planet's shadow
  // crosses the sky in features narrower than the table's rows). Both switches
  // fall back to the march the table is built with, so the image changes only
  // by the table's error there (README: Accuracy and cost).
  bool uses_sky_view(const shader::ViewParameters& v, const DrawOptions& draw_options) const {
    if (quality.sky != SkyMethod::kSkyViewTable ||
        draw_options.shadow != ShadowMode::kTransmittanceTable) {
      return false;
    }
    const double altitude = static_cast<double>(v.camera.w);
    if (altitude > kSkyViewMaxAltitudeFraction * (params.top_radius_m - params.bottom_radius_m)) {
      return false;
    }
    const double sun_elevation = std::asin(sun_zenith_cosine(v));
    const double horizon_dip =
        std::acos(std::min(1.0, params.bottom_radius_m / (params.bottom_radius_m + altitude)));
    return sun_elevation >= kSkyViewSunMargin_rad - horizon_dip;
  }

  // Brings the sky-view table up to date for the view `v` (built if the camera's
  // altitude, the sun's zenith cosine, the ground or the atmosphere changed).
  Status update_sky_view(const shader::ViewParameters& v) {
    SkyViewKey key;
    key.r = static_cast<float>(glm::length(glm::dvec3(v.camera)));
    key.h = v.camera.w;
    key.mu_s = static_cast<float>(sun_zenith_cosine(v));
    key.ground = v.ground;
    key.atmosphere_version = atmosphere_version;
    gl::PassVariant variant = base_variant(v);
    if (!sky_view || sky_view->variant() != variant ||
        sky_view->width() != quality.sky_view_width ||
        sky_view->height() != quality.sky_view_height) {
      sky_view.reset();
      Result<gl::SkyViewTable> created = gl::SkyViewTable::create(
          gl, bindings(), variant, quality.sky_view_width, quality.sky_view_height);
      if (!created) return Error{created.message()};
      sky_view.emplace(std::move(created).value());
      report.program_built = true;
      sky_view_key = SkyViewKey{};
    }
    if (key == sky_view_key) return {};
    sun_disk = fit_sun_disk(atmosphere->uniforms(), key.r, key.h, key.mu_s);
    shader::ViewParameters build{};
    build.clip_to_view = glm::mat4(1.0f);
    build.view_to_world = glm::mat4(1.0f);
    build.camera = glm::vec4(0.0f, 0.0f, key.r, key.h);
    const float sin_s = std::sqrt(std::max(0.0f, 1.0f - key.mu_s * key.mu_s));
    build.sun_direction = glm::vec4(sin_s, 0.0f, key.mu_s, 0.0f);
    build.view_samples = quality.sky_view_samples;
    build.shadow_samples = 1;
    build.ground = v.ground;
    build.multiple_scattering = v.multiple_scattering;
    build.sky_view_width = quality.sky_view_width;
    build.sky_view_height = quality.sky_view_height;
    build.sky_view_frame = sun_disk.frame;
    build.metres_per_unit = 1.0f;
    build.near_depth = -1.0f;
    build.far_depth = 1.0f;
    atmosphere->upload_view(build);
    sky_view->build(*atmosphere, vertex_array.get());
    sky_view_key = key;
    report.sky_view_built = true;
    return {};
  }

  void begin_report() {
    const RenderReport previous = report;
    report = RenderReport{};
    report.table_build_ms = previous.table_build_ms;
    report.table_compute_shader = previous.table_compute_shader;
    report.colour_fit_ms = previous.colour_fit_ms;
    report.table_mu_size = previous.table_mu_size;
    report.table_r_size = previous.table_r_size;
    report.bands = previous.bands;
    report.wavelengths = previous.wavelengths;
  }

  Status draw_sky(shader::ViewParameters view, const DrawTarget& target,
                  const DrawOptions& draw_options, GLenum depth_func) {
    const bool table = uses_sky_view(view, draw_options);
    gl::PassVariant variant = base_variant(view);
    variant.camera_model = view.camera_model;
    variant.sky_view_table = table;
    variant.output_mode = view.output_mode;
    if (Status s = ensure_pass(sky, variant); !s) return s;
    if (Status s = update_atmosphere(&view); !s) return s;
    if (table) {
      if (Status s = update_sky_view(view); !s) return s;
      view.sky_view_width = quality.sky_view_width;
      view.sky_view_height = quality.sky_view_height;
      view.sky_view_frame = sun_disk.frame;
      view.sun_disk_c0 = sun_disk.c0;
      view.sun_disk_c1 = sun_disk.c1;
      view.sun_disk_c2 = sun_disk.c2;
    }
    atmosphere->upload_view(view);
    sky->draw(*atmosphere, table ? &*sky_view : nullptr, vertex_array.get(), target, depth_func);
    report.drawn = true;
    report.sky_view_used = table;
    report.sky_variant = variant.describe();
    return {};
  }

  // Whether the composite of view `v` looks the aerial perspective up in the
  // volume: the quality asks for it, the view has aerial perspective, the
  // sunlight comes from the transmittance table, and there is no fog medium. A
  // fog layer a few scale heights thick crosses a grazing view ray within a few
  // of the volume's texels and slices: over test_gpu_aerial_perspective's views,
  // p99 errors up to 40 % in the height-fog preset (100 m scale height) seen
  // from 1 km against 1.83 % without fog, so fog is marched per pixel.
  bool uses_aerial_volume(const shader::ViewParameters& v) const {
    return quality.aerial == AerialMethod::kVolume && v.aerial_perspective != 0 &&
           v.shadow_march == 0 && !(params.fog && params.fog->mode == FogMode::kMedium);
  }

  // The volume's last slice distance (m) for view `v`: the quality's, or the
  // longest line of sight inside the atmosphere, the ray that grazes the
  // ground and leaves through the top.
  double aerial_volume_last_distance(const shader::ViewParameters& v) const {
    if (quality.aerial_volume_max_distance_m > 0.0) return quality.aerial_volume_max_distance_m;
    const double rb = params.bottom_radius_m;
    const double rt = params.top_radius_m;
    const double r = rb + static_cast<double>(v.camera.w);
    return std::sqrt(std::max(r * r - rb * rb, 0.0)) + std::sqrt(rt * rt - rb * rb);
  }

  // The volume's first slice distance (m): where the densest medium (every
  // medium at its largest density, the fog included) reaches an optical depth
  // of 0.01 (aerial_volume.glsl's bound on the linear part before it), within
  // [1 m, 1 km] and below the last slice.
  double aerial_volume_first_distance(double last_distance) const {
    const shader::AtmosphereUniforms& u = atmosphere->uniforms();
    double extinction = u.fog.mode == shader::kFogMedium ? u.fog.max_extinction : 0.0;
    double clear = 0.0;
    for (int k = 0; k < u.atmosphere.band_count; ++k) {
      const shader::AtmosphereBand& b = u.bands[k];
      const glm::dvec4 e = glm::dvec4(b.rayleigh_scattering) + glm::dvec4(b.mie_extinction) +
                           glm::dvec4(b.ozone_absorption);
      clear = std::max({clear, e.x, e.y, e.z, e.w});
    }
    extinction += clear;
    const double d = extinction > 0.0 ? 0.01 / extinction : 1000.0;
    return std::min(std::clamp(d, 1.0, 1000.0), 0.5 * last_distance);
  }

  // Brings the aerial-perspective volume up to date for the composite's view
  // `v` (rebuilt if the view, the volume's quality or the atmosphere block
  // changed) and sets `v`'s volume fields.
  Status update_aerial_volume(shader::ViewParameters& v) {
    const QualitySettings& q = quality;
    const double last = aerial_volume_last_distance(v);
    v.aerial_volume = glm::vec4(static_cast<float>(q.aerial_volume_depth),
                                static_cast<float>(aerial_volume_first_distance(last)),
                                static_cast<float>(last), 0.0f);
    shader::ViewParameters build = v;
    build.viewport = glm::vec4(0.0f, 0.0f, static_cast<float>(q.aerial_volume_width),
                               static_cast<float>(q.aerial_volume_height));
    build.view_samples = q.aerial_volume_samples;
    build.aerial_volume_slice = 0;
    gl::PassVariant variant = base_variant(v);
    variant.camera_model = v.camera_model;
    if (!aerial_volume || aerial_volume->variant() != variant ||
        aerial_volume->width() != q.aerial_volume_width ||
        aerial_volume->height() != q.aerial_volume_height ||
        aerial_volume->depth() != q.aerial_volume_depth) {
      aerial_volume.reset();
      Result<gl::AerialVolume> created =
          gl::AerialVolume::create(gl, bindings(), variant, q.aerial_volume_width,
                                   q.aerial_volume_height, q.aerial_volume_depth);
      if (!created) return Error{created.message()};
      aerial_volume.emplace(std::move(created).value());
      report.program_built = true;
      aerial_volume_key.clear();
    }
    std::vector<unsigned char> key(sizeof build + sizeof atmosphere_version);
    std::memcpy(key.data(), &build, sizeof build);
    std::memcpy(key.data() + sizeof build, &atmosphere_version, sizeof atmosphere_version);
    if (key == aerial_volume_key) return {};
    aerial_volume->build(*atmosphere, build, vertex_array.get());
    aerial_volume_key = std::move(key);
    report.aerial_volume_built = true;
    return {};
  }

  Status draw_composite(shader::ViewParameters view, const CompositeTarget& target) {
    const bool gl_fog = params.fog && params.fog->mode != FogMode::kMedium;
    if (view.aerial_perspective == 0 && !gl_fog) {
      report.composite_skipped = true;
      return {};
    }
    const bool volume = uses_aerial_volume(view);
    gl::PassVariant variant = base_variant(view);
    variant.camera_model = view.camera_model;
    variant.aerial_perspective = view.aerial_perspective != 0;
    variant.aerial_volume = volume;
    if (Status s = ensure_pass(composite, variant); !s) return s;
    if (Status s = update_atmosphere(&view); !s) return s;
    if (volume) {
      if (Status s = update_aerial_volume(view); !s) return s;
    }
    atmosphere->upload_view(view);
    if (Status s = composite->draw(*atmosphere, volume ? &*aerial_volume : nullptr,
                                   vertex_array.get(), target);
        !s) {
      return s;
    }
    report.composited = true;
    report.aerial_volume_used = volume;
    report.composite_variant = variant.describe();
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
  // The renderer uses `used` texture units (binding points) from the option's.
  auto check_range = [&](const char* field, int value, int used, GLenum limit,
                         const char* what) -> Status {
    GLint count = 0;
    api->GetIntegerv(limit, &count);
    if (value >= 0 && value + used <= count) return {};
    return Error{"atmosphere renderer: options." + std::string(field) + " = " +
                 std::to_string(value) + " is outside this context's 0.." +
                 std::to_string(count - used) + " (the renderer uses that " + what + " and the " +
                 std::to_string(used - 1) + " after it)"};
  };
  // Units T..T + 4 (renderer.h: RendererOptions::texture_unit).
  if (Status s = check_range("texture_unit", options.texture_unit, 5,
                             GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, "unit");
      !s) {
    return Error{s.message()};
  }
  if (Status s = check_range("uniform_buffer_binding", options.uniform_buffer_binding, 2,
                             GL_MAX_UNIFORM_BUFFER_BINDINGS, "binding");
      !s) {
    return Error{s.message()};
  }
  if (Result<gl::TablePath> path = gl::choose_table_path(*api, options.table_build); !path) {
    return Error{path.message()};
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

Status SkyRenderer::set_quality(const QualitySettings& quality) {
  Impl& m = *impl_;
  m.begin_report();
  if (Status s = validate(quality); !s) return Error{"atmosphere renderer: " + s.message()};
  const QualitySettings& q = m.quality;
  const bool same_table = q.transmittance_width == quality.transmittance_width &&
                          q.transmittance_height == quality.transmittance_height &&
                          q.transmittance_samples == quality.transmittance_samples;
  if (!same_table) m.changed = true;
  if (q.sky_view_samples != quality.sky_view_samples) m.sky_view_key = {};
  const bool same_multiple_scattering =
      q.multiple_scattering_width == quality.multiple_scattering_width &&
      q.multiple_scattering_height == quality.multiple_scattering_height &&
      q.multiple_scattering_zenith_directions == quality.multiple_scattering_zenith_directions &&
      q.multiple_scattering_azimuth_directions == quality.multiple_scattering_azimuth_directions &&
      q.multiple_scattering_samples == quality.multiple_scattering_samples &&
      q.multiple_scattering_iterations == quality.multiple_scattering_iterations;
  if (!same_multiple_scattering) {
    // The block carries the table's size, and the tables built from the old
    // one are out of date.
    m.changed = true;
    m.sky_view_key = {};
    m.aerial_volume_key.clear();
  }
  m.quality = quality;
  return {};
}

Status SkyRenderer::prepare() {
  Impl& m = *impl_;
  m.begin_report();
  // The programs of an engine's camera; a draw with another builds its own.
  shader::ViewParameters v{};
  set_draw_options(v, DrawOptions{});
  gl::PassVariant variant = m.base_variant(v);
  variant.camera_model = shader::kCameraMatrices;
  if (Status s = m.ensure_pass(m.sky, variant); !s) return s;
  return m.update_atmosphere(&v);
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
  return m.draw_sky(v, target, options, 0);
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
  return m.draw_sky(v, target, options,
                    view.depth == DepthConvention::kReversedZ ? GL_GEQUAL : GL_LEQUAL);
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
const QualitySettings& SkyRenderer::quality() const { return impl_->quality; }
std::string SkyRenderer::gl_description() const {
  return impl_->gl.version_string + ", " + impl_->gl.renderer_string;
}

}  // namespace atmosphere
