#include "bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <tuple>
#include <utility>

#include "atmosphere/frame_timing.h"
#include "atmosphere/headless.h"
#include "atmosphere/image_io.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/units.h"
#include "demo_frame.h"
#include "demo_scene.h"
#include "engine_gl.h"

namespace atmosphere_render {

using atmosphere::ColourSettings;
using atmosphere::Error;
using atmosphere::Image;
using atmosphere::RenderQuality;
using atmosphere::Result;
using atmosphere::Status;

// --- The configurations ---------------------------------------------------------------

namespace {

using Change = std::function<void(RenderQuality&)>;

// One knob's values: each a change to a base configuration.
struct Axis {
  const char* name;
  std::vector<Change> values;
};

Change colour(ColourSettings c) {
  return [c](RenderQuality& q) { q.colour = c; };
}
Change view_samples(int n) {
  return [n](RenderQuality& q) { q.view_samples = n; };
}
Change sky_method(atmosphere::SkyMethod method) {
  return [method](RenderQuality& q) { q.settings.sky = method; };
}
Change aerial_method(atmosphere::AerialMethod method) {
  return [method](RenderQuality& q) { q.settings.aerial = method; };
}
Change sky_view_size(int w, int h) {
  return [w, h](RenderQuality& q) {
    q.settings.sky_view_width = w;
    q.settings.sky_view_height = h;
  };
}
Change sky_view_samples(int n) {
  return [n](RenderQuality& q) { q.settings.sky_view_samples = n; };
}
Change volume_size(int w, int h) {
  return [w, h](RenderQuality& q) {
    q.settings.aerial_volume_width = w;
    q.settings.aerial_volume_height = h;
  };
}
Change volume_depth(int d) {
  return [d](RenderQuality& q) { q.settings.aerial_volume_depth = d; };
}
Change volume_samples(int n) {
  return [n](RenderQuality& q) { q.settings.aerial_volume_samples = n; };
}
Change transmittance_size(int w, int h) {
  return [w, h](RenderQuality& q) {
    q.settings.transmittance_width = w;
    q.settings.transmittance_height = h;
  };
}
Change transmittance_samples(int n) {
  return [n](RenderQuality& q) { q.settings.transmittance_samples = n; };
}

// Around the library's defaults (the sky-view table and the volume): the colour,
// the view samples, and each path marched instead, alone and both (the time
// the tables save). Few values: a march costs seconds per frame on llvmpipe.
std::vector<Axis> axes_around_default() {
  const Change sky_march = sky_method(atmosphere::SkyMethod::kMarch);
  const Change aerial_march = aerial_method(atmosphere::AerialMethod::kMarch);
  return {
      {"colour",
       {colour(ColourSettings::rgb()), colour(ColourSettings::spectral(16)),
        colour(ColourSettings::spectral(48))}},
      {"view samples", {view_samples(16), view_samples(48), view_samples(64)}},
      {"sky", {sky_march}},
      {"aerial", {aerial_march}},
      {"both marched", {[=](RenderQuality& q) {
         sky_march(q);
         aerial_march(q);
       }}},
  };
}

// The fast paths (the sky-view table and the volume on, the default's sizes):
// every table's size and samples, the colour and the view samples (which the
// sky keeps above the atmosphere, where it marches).
std::vector<Axis> axes_around_fast_paths() {
  return {
      {"colour",
       {colour(ColourSettings::rgb()), colour(ColourSettings::spectral(8)),
        colour(ColourSettings::spectral(16)), colour(ColourSettings::spectral(48))}},
      {"view samples", {view_samples(16), view_samples(64)}},
      {"sky-view size",
       {sky_view_size(64, 32), sky_view_size(96, 64), sky_view_size(128, 96),
        sky_view_size(256, 192), sky_view_size(384, 256)}},
      {"sky-view samples",
       {sky_view_samples(8), sky_view_samples(16), sky_view_samples(64), sky_view_samples(128)}},
      {"volume size",
       {volume_size(16, 16), volume_size(24, 24), volume_size(48, 48), volume_size(64, 64)}},
      {"volume depth", {volume_depth(16), volume_depth(48), volume_depth(64)}},
      {"volume samples",
       {volume_samples(4), volume_samples(8), volume_samples(32), volume_samples(64)}},
      {"transmittance size",
       {transmittance_size(64, 32), transmittance_size(128, 64), transmittance_size(256, 128),
        transmittance_size(1024, 512)}},
      {"transmittance samples",
       {transmittance_samples(50), transmittance_samples(100), transmittance_samples(500)}},
  };
}

// Several knobs at once on the fast paths: cheap ones (small tables, few
// samples and wavelengths) and accurate ones (large tables, many samples).
std::vector<RenderQuality> combinations(const RenderQuality& fast) {
  std::vector<RenderQuality> out;
  using Tables = std::tuple<Change, Change, Change>;
  for (const ColourSettings& c : {ColourSettings::rgb(), ColourSettings::spectral(8)}) {
    for (const auto& [sky, volume, samples] : std::vector<Tables>{
             {sky_view_size(96, 64), volume_size(16, 16), volume_samples(8)},
             {sky_view_size(64, 32), volume_size(16, 16), volume_samples(4)},
             {sky_view_size(128, 96), volume_size(24, 24), volume_samples(8)},
         }) {
      RenderQuality q = fast;
      q.colour = c;
      view_samples(16)(q);
      sky(q);
      sky_view_samples(16)(q);
      volume(q);
      volume_depth(16)(q);
      samples(q);
      transmittance_size(256, 128)(q);
      out.push_back(q);
    }
  }
  for (const ColourSettings& c : {ColourSettings::spectral(24), ColourSettings::spectral(48)}) {
    RenderQuality q = fast;
    q.colour = c;
    view_samples(64)(q);
    sky_view_size(256, 192)(q);
    sky_view_samples(64)(q);
    volume_size(48, 48)(q);
    volume_depth(64)(q);
    volume_samples(32)(q);
    out.push_back(q);
  }
  RenderQuality q = fast;
  view_samples(64)(q);
  sky_view_size(384, 256)(q);
  sky_view_samples(128)(q);
  volume_size(64, 64)(q);
  volume_depth(64)(q);
  volume_samples(64)(q);
  out.push_back(q);
  return out;
}

}  // namespace

std::vector<BenchConfig> bench_configs(bool quick) {
  std::vector<RenderQuality> qualities = {RenderQuality{}};
  for (const std::string& name : atmosphere::quality_preset_names()) {
    qualities.push_back(atmosphere::quality_preset(name).value());
  }
  if (!quick) {
    const RenderQuality base;
    for (const Axis& axis : axes_around_default()) {
      for (const Change& change : axis.values) {
        RenderQuality q = base;
        change(q);
        qualities.push_back(q);
      }
    }
    RenderQuality fast = base;
    sky_method(atmosphere::SkyMethod::kSkyViewTable)(fast);
    aerial_method(atmosphere::AerialMethod::kVolume)(fast);
    qualities.push_back(fast);
    for (const Axis& axis : axes_around_fast_paths()) {
      for (const Change& change : axis.values) {
        RenderQuality q = fast;
        change(q);
        qualities.push_back(q);
      }
    }
    for (const RenderQuality& q : combinations(fast)) qualities.push_back(q);
  }

  std::map<std::string, std::string> preset_of;
  for (const std::string& name : atmosphere::quality_preset_names()) {
    preset_of[atmosphere::to_string(atmosphere::quality_preset(name).value())] = name;
  }
  const std::string default_name = atmosphere::to_string(RenderQuality{});
  std::vector<BenchConfig> configs;
  for (const RenderQuality& q : qualities) {
    BenchConfig c;
    c.quality = q;
    c.name = atmosphere::to_string(q);
    const bool seen = std::any_of(configs.begin(), configs.end(),
                                  [&](const BenchConfig& o) { return o.name == c.name; });
    if (seen) continue;
    if (const auto p = preset_of.find(c.name); p != preset_of.end()) c.preset = p->second;
    c.is_default = c.name == default_name;
    configs.push_back(std::move(c));
  }
  return configs;
}

// --- The suite ----------------------------------------------------------------------------

namespace {

atmosphere::SkyView suite_view(atmosphere::CameraModel model, int width, int height,
                               double altitude_m, double sun_elevation_deg) {
  atmosphere::SkyView v;
  v.camera.model = model;
  v.camera.width = width;
  v.camera.height = height;
  v.camera.fov_rad = atmosphere::radians(90.0);
  v.altitude_m = altitude_m;
  v.sun_elevation_rad = atmosphere::radians(sun_elevation_deg);
  v.sun_azimuth_rad = atmosphere::radians(30.0);
  return v;
}

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

std::vector<SuiteView> bench_suite(SuiteSize size) {
  struct Plan {
    int fisheye = 0;
    int equirect_w = 0, equirect_h = 0;
    std::vector<double> sky_altitudes, sky_elevations;
    int scene_w = 0, scene_h = 0;
    std::vector<double> scene_altitudes, scene_elevations;
  };
  Plan plan;
  switch (size) {
    case SuiteSize::kFull:
      plan = {48,
              64,
              32,
              {0, 1000, 10000, 60000, 100000},
              {-4, 2, 10, 30, 60, 90},
              64,
              36,
              {1, 1000, 10000},
              {-4, 2, 10, 30, 60, 90}};
      break;
    case SuiteSize::kQuick:
      plan = {32, 48, 24, {0, 100000}, {-4, 2, 30, 90}, 48, 27, {1, 10000}, {-4, 2, 30}};
      break;
    case SuiteSize::kTiny:
      plan = {0, 16, 8, {0}, {10}, 16, 9, {1}, {10}};
      break;
  }
  std::vector<SuiteView> suite;
  using atmosphere::CameraModel;
  for (CameraModel model : {CameraModel::kFisheye, CameraModel::kEquirect}) {
    const bool fisheye = model == CameraModel::kFisheye;
    if (fisheye && plan.fisheye == 0) continue;
    for (double altitude : plan.sky_altitudes) {
      for (double elevation : plan.sky_elevations) {
        SuiteView v;
        v.name = std::string("sky-") + (fisheye ? "fisheye" : "equirect") + "-alt" +
                 number_text(altitude) + "-sun" + number_text(elevation);
        v.view = suite_view(model, fisheye ? plan.fisheye : plan.equirect_w,
                            fisheye ? plan.fisheye : plan.equirect_h, altitude, elevation);
        suite.push_back(v);
      }
    }
  }
  for (double altitude : plan.scene_altitudes) {
    for (double elevation : plan.scene_elevations) {
      SuiteView v;
      v.name = "scene-alt" + number_text(altitude) + "-sun" + number_text(elevation);
      v.scene = true;
      v.view =
          suite_view(CameraModel::kPerspective, plan.scene_w, plan.scene_h, altitude, elevation);
      suite.push_back(v);
    }
  }
  return suite;
}

atmosphere::AtmosphereParams bench_sky_atmosphere() { return atmosphere::earth_preset(); }

atmosphere::AtmosphereParams bench_scene_atmosphere() {
  // presets/fog/exp2.json, here so that the tool needs no files: an engine's
  // fog over the aerial perspective. Not a fog medium: the composite marches
  // those per pixel (renderer.cpp, uses_aerial_volume), whatever the quality.
  constexpr const char* kExp2Fog = R"({
    "mode": "exp2",
    "density_per_m": 0.0008,
    "colour": [3000, 3000, 3000],
    "distance": "radial"
  })";
  atmosphere::AtmosphereParams params = atmosphere::earth_preset();
  params.fog = atmosphere::fog_from_json(kExp2Fog, "bench exp2 fog").value();
  return params;
}

// --- The reference images ------------------------------------------------------------------

namespace {

// Bump when the cached images' meaning changes.
constexpr const char* kCacheVersion = "atmosphere-bench-reference-3";

std::string cache_key(const atmosphere::AtmosphereParams& params,
                      const atmosphere::ReferenceOptions& options, const SuiteView& v) {
  char text[512];
  const atmosphere::Camera& c = v.view.camera;
  std::snprintf(text, sizeof text,
                "%s\nview model %d size %dx%d fov %.17g yaw %.17g pitch %.17g altitude %.17g "
                "sun %.17g %.17g scene %s\nreference wavelengths %zu view %d shadow %d sun "
                "disk %d ground %d\n",
                kCacheVersion, static_cast<int>(c.model), c.width, c.height, c.fov_rad, c.yaw_rad,
                c.pitch_rad, v.view.altitude_m, v.view.sun_elevation_rad, v.view.sun_azimuth_rad,
                v.scene ? "demo" : "none", options.wavelengths_nm.size(), options.view_samples,
                options.shadow_samples, options.sun_disk ? 1 : 0, options.ground ? 1 : 0);
  return text + atmosphere::params_to_json(params);
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string cache_path(const std::string& dir, const std::string& key) {
  char name[64];
  std::snprintf(name, sizeof name, "/reference-%016llx.bin",
                static_cast<unsigned long long>(fnv1a(key)));
  return dir + name;
}

// The file: the key's length and text (checked on reading, so a hash collision
// or an edited file is a miss), the size, then RGBA floats.
std::optional<Image> read_cached(const std::string& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t length = 0;
  in.read(reinterpret_cast<char*>(&length), sizeof length);
  if (!in || length != key.size()) return std::nullopt;
  std::string stored(length, '\0');
  in.read(stored.data(), static_cast<std::streamsize>(length));
  std::int32_t size[2] = {0, 0};
  in.read(reinterpret_cast<char*>(size), sizeof size);
  if (!in || stored != key || size[0] <= 0 || size[1] <= 0) return std::nullopt;
  Image image(size[0], size[1]);
  in.read(reinterpret_cast<char*>(image.pixels.data()),
          static_cast<std::streamsize>(image.pixels.size() * sizeof(glm::vec4)));
  if (!in) return std::nullopt;
  return image;
}

Status write_cached(const std::string& path, const std::string& key, const Image& image) {
  std::vector<std::uint8_t> bytes;
  auto append = [&](const void* data, size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes.insert(bytes.end(), p, p + n);
  };
  const std::uint64_t length = key.size();
  append(&length, sizeof length);
  append(key.data(), key.size());
  const std::int32_t size[2] = {image.width, image.height};
  append(size, sizeof size);
  append(image.pixels.data(), image.pixels.size() * sizeof(glm::vec4));
  return atmosphere::write_file_atomically(path, bytes);
}

}  // namespace

// --- The run -------------------------------------------------------------------------------

namespace {

double seconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

// The frame timed: the demo scene as `render --scene demo` shows it, with the
// sun in view.
atmosphere::SkyView timed_view(int width, int height) {
  atmosphere::SkyView v =
      suite_view(atmosphere::CameraModel::kPerspective, width, height, 1.0, 10.0);
  return v;
}

// The view of timed frame pair k: the camera's yaw and the sun's elevation
// nudged by +-0.05 degrees (the sign alternating), so that consecutive pairs
// differ and the per-frame tables are rebuilt.
atmosphere::SkyView nudged(const atmosphere::SkyView& base, int k) {
  atmosphere::SkyView v = base;
  const double delta = atmosphere::radians(k % 2 == 0 ? 0.05 : -0.05);
  v.camera.yaw_rad += delta;
  v.sun_elevation_rad += delta;
  return v;
}

struct Worst {
  double mean_l = 0.0, p99_l = 0.0, mean_de = 0.0, p99_de = 0.0;
  void add(const atmosphere::ImageDifference& d) {
    mean_l = std::max(mean_l, d.mean_relative_luminance_error);
    p99_l = std::max(p99_l, d.p99_relative_luminance_error);
    mean_de = std::max(mean_de, d.mean_delta_e2000);
    p99_de = std::max(p99_de, d.p99_delta_e2000);
  }
};

class Bench {
 public:
  explicit Bench(const BenchOptions& options) : options_(options) {}

  Result<BenchResult> run() {
    const auto begin = std::chrono::steady_clock::now();
    Result<atmosphere::HeadlessContext> context = atmosphere::HeadlessContext::create();
    if (!context) return Error{context.message()};
    const atmosphere::GlProcLoader loader = context->loader();
    loader_ = loader;
    Result<EngineGl> gl = EngineGl::load(loader);
    if (!gl) return Error{gl.message()};
    gl_ = &gl.value();
    Result<atmosphere::FrameClock> clock = atmosphere::FrameClock::create(loader);
    if (!clock) return Error{clock.message()};
    clock_ = &clock.value();
    Result<atmosphere::EmptyPass> empty = atmosphere::EmptyPass::create(loader);
    if (!empty) return Error{empty.message()};
    empty_ = &empty.value();
    // One renderer per atmosphere, kept over the configurations (as an engine
    // keeps its renderer when the quality changes).
    Result<atmosphere::SkyRenderer> scene_renderer = atmosphere::SkyRenderer::create(loader);
    Result<atmosphere::SkyRenderer> sky_renderer = atmosphere::SkyRenderer::create(loader);
    if (!scene_renderer) return Error{scene_renderer.message()};
    if (!sky_renderer) return Error{sky_renderer.message()};
    if (Status s = scene_renderer->set_atmosphere(bench_scene_atmosphere()); !s) {
      return Error{s.message()};
    }
    if (Status s = sky_renderer->set_atmosphere(bench_sky_atmosphere()); !s) {
      return Error{s.message()};
    }
    scene_renderer_ = &scene_renderer.value();
    sky_renderer_ = &sky_renderer.value();

    BenchResult result;
    result.gl_description = context->description();
    const auto reference_begin = std::chrono::steady_clock::now();
    if (Status s = prepare_suite(); !s) return Error{s.message()};
    result.reference_seconds = seconds_since(reference_begin);

    const atmosphere::SkyView frame_view = timed_view(options_.frame_width, options_.frame_height);
    Result<DemoFrame> frame =
        DemoFrame::create(*gl_, make_demo_scene(atmosphere::sun_direction(frame_view)),
                          options_.frame_width, options_.frame_height);
    if (!frame) return Error{frame.message()};
    timed_frame_ = &frame.value();

    for (size_t i = 0; i < options_.configs.size(); ++i) {
      const BenchConfig& config = options_.configs[i];
      const auto config_begin = std::chrono::steady_clock::now();
      Result<BenchRow> row = measure(config, frame_view);
      if (!row) return Error{"configuration '" + config.name + "': " + row.message()};
      if (options_.log) {
        const atmosphere::QualityMeasurement& m = row->measured;
        char line[512];
        std::snprintf(line, sizeof line,
                      "config %zu/%zu: %s%s: %.1f ms = %.1fx empty (%.2f ms), tables %.1f ms, "
                      "mean %.3f%% p99 %.3f%% dE %.3f p99 dE %.3f (%.0f s)",
                      i + 1, options_.configs.size(), config.name.c_str(),
                      config.preset ? (" [" + *config.preset + "]").c_str() : "", m.frame_ms,
                      m.ratio, m.empty_pass_ms, m.tables_ms, 100 * m.mean_luminance_error,
                      100 * m.p99_luminance_error, m.mean_ciede2000, m.p99_ciede2000,
                      seconds_since(config_begin));
        options_.log(line);
      }
      result.rows.push_back(std::move(row).value());
    }
    result.total_seconds = seconds_since(begin);
    return result;
  }

 private:
  struct PreparedView {
    const SuiteView* suite = nullptr;
    Image reference;
    std::optional<DemoFrame> frame;                     // scene views
    std::optional<atmosphere::OffscreenTarget> target;  // sky views
  };

  // The reference images (from the cache where they are there) and each view's
  // GL objects.
  Status prepare_suite() {
    const atmosphere::ReferenceOptions reference_options;
    const atmosphere::ReferenceIntegrator sky_reference(bench_sky_atmosphere(), reference_options);
    const atmosphere::ReferenceIntegrator scene_reference(bench_scene_atmosphere(),
                                                          reference_options);
    for (size_t i = 0; i < options_.suite.size(); ++i) {
      const SuiteView& v = options_.suite[i];
      const auto begin = std::chrono::steady_clock::now();
      PreparedView p;
      p.suite = &v;
      const atmosphere::ReferenceIntegrator& reference = v.scene ? scene_reference : sky_reference;
      std::shared_ptr<const DemoScene> scene;
      if (v.scene) {
        scene =
            std::make_shared<const DemoScene>(make_demo_scene(atmosphere::sun_direction(v.view)));
      }
      const std::string key = cache_key(reference.params(), reference_options, v);
      std::optional<Image> cached;
      if (!options_.reference_cache.empty()) {
        cached = read_cached(cache_path(options_.reference_cache, key), key);
      }
      if (cached) {
        p.reference = std::move(*cached);
      } else {
        p.reference =
            reference.render(v.view, nullptr, {},
                             scene ? reference_scene(scene, reference.params().bottom_radius_m)
                                   : atmosphere::Scene{});
        if (!options_.reference_cache.empty()) {
          if (Status s = write_cached(cache_path(options_.reference_cache, key), key, p.reference);
              !s) {
            return Error{"reference cache: " + s.message()};
          }
        }
      }
      if (v.scene) {
        Result<DemoFrame> frame =
            DemoFrame::create(*gl_, *scene, v.view.camera.width, v.view.camera.height);
        if (!frame) return Error{frame.message()};
        p.frame.emplace(std::move(frame).value());
      } else {
        Result<atmosphere::OffscreenTarget> target =
            atmosphere::OffscreenTarget::create(loader_, v.view.camera.width, v.view.camera.height);
        if (!target) return Error{target.message()};
        p.target.emplace(std::move(target).value());
      }
      if (options_.log) {
        char line[256];
        std::snprintf(line, sizeof line, "reference %zu/%zu: %s %dx%d (%s, %.1f s)", i + 1,
                      options_.suite.size(), v.name.c_str(), v.view.camera.width,
                      v.view.camera.height, cached ? "cached" : "rendered", seconds_since(begin));
        options_.log(line);
      }
      views_.push_back(std::move(p));
    }
    return {};
  }

  Result<BenchRow> measure(const BenchConfig& config, const atmosphere::SkyView& frame_view) {
    const RenderQuality& q = config.quality;
    if (Status s = q.apply(*scene_renderer_); !s) return Error{s.message()};
    if (Status s = q.apply(*sky_renderer_); !s) return Error{s.message()};
    atmosphere::DrawOptions draw;
    atmosphere::CompositeOptions composite;
    q.apply(draw);
    q.apply(composite);
    // Against the reference integrator: single scattering on both sides (the
    // multiple-scattering table is measured by atmosphere-compare
    // --scattering-orders all and tests/test_gpu_multiple_scattering.cpp).
    draw.multiple_scattering = false;
    composite.multiple_scattering = false;

    BenchRow row;
    row.config = config;
    Result<Timing> timing = time_config(draw, composite, frame_view);
    if (!timing) return Error{timing.message()};
    row.frames = timing->frames;

    Worst worst;
    for (PreparedView& p : views_) {
      Result<Image> image = render_view(p, draw, composite);
      if (!image) return Error{p.suite->name + ": " + image.message()};
      ViewError e;
      e.view = p.suite->name;
      e.scene = p.suite->scene;
      e.difference = atmosphere::compare_images(*image, p.reference);
      worst.add(e.difference);
      row.views.push_back(std::move(e));
    }

    atmosphere::QualityMeasurement& m = row.measured;
    m.config = config.name;
    m.preset = config.preset;
    m.is_default = config.is_default;
    m.frame_ms = timing->frame_ms;
    m.empty_pass_ms = timing->empty_ms;
    m.ratio = timing->empty_ms > 0.0 ? timing->frame_ms / timing->empty_ms : 0.0;
    m.tables_ms = timing->tables_ms;
    m.mean_luminance_error = worst.mean_l;
    m.p99_luminance_error = worst.p99_l;
    m.mean_ciede2000 = worst.mean_de;
    m.p99_ciede2000 = worst.p99_de;
    return row;
  }

  struct Timing {
    double frame_ms = 0.0;
    double empty_ms = 0.0;
    double tables_ms = 0.0;
    int frames = 0;
  };

  Result<Timing> time_config(const atmosphere::DrawOptions& draw,
                             const atmosphere::CompositeOptions& composite,
                             const atmosphere::SkyView& base) {
    Timing t;
    // The empty pass, into the frame's colour target, just before the frames.
    const unsigned target = timed_frame_->colour_framebuffer();
    auto empty_frame = [&] { empty_->draw(target, timed_frame_->width(), timed_frame_->height()); };
    std::vector<double> empty_ms;
    for (int i = 0; i < 2; ++i) clock_->time_ms(empty_frame);
    for (int i = 0; i < 11; ++i) empty_ms.push_back(clock_->time_ms(empty_frame));
    t.empty_ms = atmosphere::median(empty_ms);

    Status failed;
    DemoFrameReport report;
    auto frame_of = [&](const atmosphere::SkyView& view) {
      return [&, view] {
        Result<DemoFrameReport> r = timed_frame_->draw(*scene_renderer_, view, draw, composite);
        if (r) {
          report = *r;
        } else {
          failed = Error{r.message()};
        }
      };
    };
    // Untimed: the first frame compiles what this configuration needs (and
    // says whether it has per-frame tables).
    clock_->time_ms(frame_of(nudged(base, -1)));
    if (!failed) return Error{failed.message()};
    const bool tables = report.sky_view_used() || report.aerial_volume_used();
    std::vector<double> rebuilt_ms, repeated_ms;
    const auto begin = std::chrono::steady_clock::now();
    if (!tables) {
      // Nothing per frame to rebuild: every frame is the same work.
      for (int k = 0; k < 2 * options_.max_pairs; ++k) {
        if (k >= options_.min_frames && seconds_since(begin) > options_.time_budget_s) break;
        rebuilt_ms.push_back(clock_->time_ms(frame_of(nudged(base, k))));
        if (!failed) return Error{failed.message()};
      }
      t.frames = static_cast<int>(rebuilt_ms.size());
      t.frame_ms = atmosphere::median(rebuilt_ms);
      return t;
    }
    // Pairs: a nudged view (every table rebuilt), then the same view again
    // (nothing rebuilt).
    for (int k = 0; k < options_.max_pairs; ++k) {
      if (k >= options_.min_pairs && seconds_since(begin) > options_.time_budget_s) break;
      const atmosphere::SkyView view = nudged(base, k);
      rebuilt_ms.push_back(clock_->time_ms(frame_of(view)));
      if (!failed) return Error{failed.message()};
      if ((report.sky_view_used() && !report.sky_view_built()) ||
          (report.aerial_volume_used() && !report.aerial_volume_built())) {
        return Error{"a nudged frame did not rebuild its per-frame tables (sky-view table " +
                     std::string(report.sky_view_built() ? "rebuilt" : "not rebuilt") +
                     ", aerial-perspective volume " +
                     (report.aerial_volume_built() ? "rebuilt" : "not rebuilt") +
                     "): the frame would not include them"};
      }
      repeated_ms.push_back(clock_->time_ms(frame_of(view)));
      if (!failed) return Error{failed.message()};
      if ((report.sky_view_built() || report.aerial_volume_built()) && options_.log) {
        options_.log(
            "warning: a repeated frame rebuilt a per-frame table (the renderer's change "
            "detection saw a change): tables_ms understates the builds");
      }
    }
    t.frames = static_cast<int>(rebuilt_ms.size() + repeated_ms.size());
    t.frame_ms = atmosphere::median(rebuilt_ms);
    t.tables_ms = std::max(0.0, t.frame_ms - atmosphere::median(repeated_ms));
    return t;
  }

  Result<Image> render_view(PreparedView& p, const atmosphere::DrawOptions& draw,
                            const atmosphere::CompositeOptions& composite) {
    if (p.frame) {
      Result<DemoFrameReport> r = p.frame->draw(*scene_renderer_, p.suite->view, draw, composite);
      if (!r) return Error{r.message()};
      return p.frame->read();
    }
    p.target->clear(0.0f);
    if (Status s = sky_renderer_->draw(p.suite->view, p.target->draw_target(), draw); !s) {
      return Error{s.message()};
    }
    return p.target->read();
  }

  const BenchOptions& options_;
  atmosphere::GlProcLoader loader_;
  const EngineGl* gl_ = nullptr;
  const atmosphere::FrameClock* clock_ = nullptr;
  const atmosphere::EmptyPass* empty_ = nullptr;
  atmosphere::SkyRenderer* scene_renderer_ = nullptr;
  atmosphere::SkyRenderer* sky_renderer_ = nullptr;
  DemoFrame* timed_frame_ = nullptr;
  std::vector<PreparedView> views_;
};

}  // namespace

Result<BenchResult> run_bench(const BenchOptions& options) {
  Bench bench(options);
  return bench.run();
}

}  // namespace atmosphere_render
