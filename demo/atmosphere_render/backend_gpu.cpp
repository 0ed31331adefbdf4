// The GPU backend (the default): the library's SkyRenderer (GLSL 3.30 sky shader
// with the transmittance table) on an OSMesa context, read back as floats. The
// PNG is encoded from those floats by colour.h (as for every backend), so a PNG
// and a PFM of the same view always agree; the shader's own tone-mapped output
// matches it to +-1 of 255 (tests/test_gpu_context.cpp).
//
// One backend object keeps one OSMesa context, the tool's GL and one
// SkyRenderer for all its renders (a sweep's points): each render sets the
// atmosphere, the quality and the colour, and the renderer rebuilds only the
// tables whose inputs changed; RenderOutput::rebuilds says what it rebuilt.
// A render's image is the same as a fresh renderer's (tests/test_cli_sweep.cpp
// compares a resumed sweep with an uninterrupted one byte for byte).
//
// A scene is drawn as an engine draws one, through the library's public API
// only: the tool's own GL objects (engine_gl.h) in the context, then the
// renderer's sky and composite passes over them.
//  - --scene demo: one frame of demo_frame.h (the geometry into colour + depth,
//    the sky at the far plane with draw(SceneView), then composite(SceneView)).
//  - --scene-distance: an R32F distance texture cleared to the distance; the sky
//    pass (for the alpha: where the camera has a ray), the colour set to the
//    scene's, then composite(SkyView) from the distance texture: every pixel with
//    a ray is the scene point.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "atmosphere/headless.h"
#include "atmosphere/renderer.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/text_input.h"
#include "backend.h"
#include "cli_common.h"
#include "demo_frame.h"
#include "engine_gl.h"
#include "scene_camera.h"

namespace atmosphere_render {
namespace {

using atmosphere::Error;
using atmosphere::Image;
using atmosphere::Result;
using atmosphere::Status;

// Adds what one renderer call rebuilt (its report) to a render's rebuilds.
void note_rebuilds(const atmosphere::RenderReport& report, Rebuilds* rebuilds) {
  rebuilds->transmittance |= report.table_built;
  rebuilds->multiple_scattering |= report.multiple_scattering_built;
  rebuilds->colour_fit |= report.colour_fit_built;
  rebuilds->sky_view |= report.sky_view_built;
  rebuilds->aerial_volume |= report.aerial_volume_built;
  rebuilds->programs |= report.program_built;
}

// What every frame needs: the tool's GL, the renderer and the pass options,
// and where the renderer's rebuilds are noted.
struct Frame {
  const EngineGl& gl;
  atmosphere::SkyRenderer& renderer;
  const atmosphere::SkyView& view;
  atmosphere::DrawOptions draw;
  atmosphere::CompositeOptions composite;
  Rebuilds* rebuilds;
  atmosphere::Viewport viewport() const { return {0, 0, view.camera.width, view.camera.height}; }
  void note() const { note_rebuilds(renderer.last_report(), rebuilds); }
};

// An RGBA32F colour texture of the view's size and a framebuffer holding only it.
struct ColourTarget {
  GlObject texture;
  GlObject framebuffer;
};
Result<ColourTarget> make_colour_target(const Frame& f) {
  Result<GlObject> texture =
      make_texture(f.gl, GL_RGBA32F, GL_RGBA, f.view.camera.width, f.view.camera.height);
  if (!texture) return Error{texture.message()};
  Result<GlObject> framebuffer = make_framebuffer(f.gl, texture->get(), 0);
  if (!framebuffer) return Error{framebuffer.message()};
  return ColourTarget{std::move(texture).value(), std::move(framebuffer).value()};
}

void clear_colour(const EngineGl& gl, GLuint framebuffer, const glm::vec4& value) {
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl.ClearBufferfv(GL_COLOR, 0, &value[0]);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
}

Result<Image> render_sky(const Frame& f) {
  Result<ColourTarget> target = make_colour_target(f);
  if (!target) return Error{target.message()};
  const GLuint framebuffer = target->framebuffer.get();
  clear_colour(f.gl, framebuffer, glm::vec4(0.0f));
  if (Status s = f.renderer.draw(f.view, {framebuffer, f.viewport()}, f.draw); !s) {
    return Error{s.message()};
  }
  f.note();
  return read_colour(f.gl, framebuffer, f.view.camera.width, f.view.camera.height);
}

Result<Image> render_distance_scene(const Frame& f, const RenderScene& scene) {
  Result<ColourTarget> target = make_colour_target(f);
  if (!target) return Error{target.message()};
  const GLuint framebuffer = target->framebuffer.get();
  Result<GlObject> distance =
      make_texture(f.gl, GL_R32F, GL_RED, f.view.camera.width, f.view.camera.height);
  if (!distance) return Error{distance.message()};
  Result<GlObject> distance_framebuffer = make_framebuffer(f.gl, distance->get(), 0);
  if (!distance_framebuffer) return Error{distance_framebuffer.message()};
  clear_colour(f.gl, distance_framebuffer->get(), glm::vec4(static_cast<float>(scene.distance_m)));

  // The sky pass writes alpha 1 where the camera has a view ray and 0 elsewhere
  // (outside a fisheye's circle); the scene's colour then replaces its rgb
  // (glClearBuffer obeys the colour mask), and the composite puts the air and
  // fog in front of it.
  clear_colour(f.gl, framebuffer, glm::vec4(0.0f));
  if (Status s = f.renderer.draw(f.view, {framebuffer, f.viewport()}, f.draw); !s) {
    return Error{s.message()};
  }
  f.note();
  f.gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  clear_colour(f.gl, framebuffer, glm::vec4(glm::vec3(scene.colour), 0.0f));
  f.gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const atmosphere::CompositeTarget composite{framebuffer, f.viewport(), distance->get(),
                                              atmosphere::SceneDepth::kDistanceTexture};
  if (Status s = f.renderer.composite(f.view, composite, f.composite); !s) {
    return Error{s.message()};
  }
  f.note();
  return read_colour(f.gl, framebuffer, f.view.camera.width, f.view.camera.height);
}

Result<Image> render_demo_scene(const Frame& f, const DemoScene& scene, bool* reversed_z) {
  Result<DemoFrame> frame =
      DemoFrame::create(f.gl, scene, f.view.camera.width, f.view.camera.height);
  if (!frame) return Error{frame.message()};
  *reversed_z = frame->reversed_z();
  Result<DemoFrameReport> drawn = frame->draw(f.renderer, f.view, f.draw, f.composite);
  if (!drawn) return Error{drawn.message()};
  note_rebuilds(drawn->sky, f.rebuilds);
  note_rebuilds(drawn->composite, f.rebuilds);
  return frame->read();
}

class GpuBackend final : public Backend {
 public:
  void add_options(CLI::App& render) override {
    const std::string group = "GPU backend";
    render
        .add_option("--gpu-view-samples", view_samples_,
                    "Quadrature intervals along each view ray, for the sky and the scene's "
                    "aerial perspective (GPU)")
        ->group(group)
        ->capture_default_str();
    render.add_option("--colour", colour_, "GPU colour mode: spectral or rgb")
        ->check(CLI::IsMember({"spectral", "rgb"}))
        ->group(group)
        ->capture_default_str();
    render
        .add_flag("--shadow-march", shadow_march_,
                  "March a shadow ray at every sample instead of the table (GPU)")
        ->group(group);
  }

  Status check_options(const RenderOptions& options) const override {
    if (options.scattering_orders && *options.scattering_orders != "1" &&
        *options.scattering_orders != "all") {
      return atmosphere::Error{"--scattering-orders: '" +
                               atmosphere::excerpt(*options.scattering_orders) +
                               "' is not valid for the gpu backend; valid: 1 (single "
                               "scattering) or all (the multiple-scattering table, the default)"};
    }
    return check_int_range("--gpu-view-samples", view_samples_, 1, 1024);
  }

  int max_wavelengths() const override { return atmosphere::ColourSettings::kMaxWavelengths; }

  Result<RenderOutput> render(const atmosphere::AtmosphereParams& params,
                              const atmosphere::SkyView& view,
                              const RenderOptions& options) override {
    using namespace atmosphere;  // NOLINT
    Result<Session*> session = open_session();
    if (!session) return Error{session.message()};
    SkyRenderer& renderer = (*session)->renderer;
    // Only what differs from the previous render is rebuilt.
    if (Status s = renderer.set_atmosphere(params); !s) return Error{s.message()};
    // A quality level (--quality, --error-budget) sets the tables, the view
    // samples and the colour; else the flags do.
    RenderQuality quality;
    if (options.quality) {
      quality = *options.quality;
    } else {
      quality.view_samples = view_samples_;
      quality.colour = colour_ == "rgb" ? ColourSettings::rgb()
                                        : ColourSettings::spectral(options.wavelengths.value_or(
                                              ColourSettings::kDefaultSpectralWavelengths));
    }
    if (Status s = quality.apply(renderer); !s) return Error{s.message()};
    const ShadowMode shadow =
        shadow_march_ ? ShadowMode::kShadowMarch : ShadowMode::kTransmittanceTable;
    Rebuilds rebuilds;
    Frame frame{(*session)->gl, renderer, view, {}, {}, &rebuilds};
    frame.draw.exposure = options.exposure;
    frame.draw.sun_disk = options.sun_disk;
    quality.apply(frame.draw);
    frame.draw.shadow = shadow;
    quality.apply(frame.composite);
    frame.composite.shadow = shadow;
    const bool multiple = options.scattering_orders.value_or("all") == "all";
    frame.draw.multiple_scattering = multiple;
    frame.composite.multiple_scattering = multiple;
    if (options.progress) options.progress(0.0);

    RenderOutput out;
    std::string depth_note;
    Result<Image> image = Error{""};
    switch (options.scene.kind) {
      case RenderScene::Kind::kNone:
        image = render_sky(frame);
        break;
      case RenderScene::Kind::kDistance:
        image = render_distance_scene(frame, options.scene);
        break;
      case RenderScene::Kind::kDemo: {
        bool reversed_z = false;
        image = render_demo_scene(frame, *options.scene.demo, &reversed_z);
        depth_note = reversed_z ? ", reversed-Z float depth" : ", standard depth";
        break;
      }
    }
    if (!image) return Error{image.message()};
    out.image = std::move(image).value();
    // The table's figures stay in every report after its build.
    const RenderReport report = renderer.last_report();
    out.rebuilds = rebuilds;
    if (options.progress) options.progress(1.0);
    char summary[200];
    // The table is built on the GPU, asynchronously: the report's time is
    // the passes' issue, not their run (bench_gpu_tables times that).
    std::snprintf(summary, sizeof summary,
                  "%s, %d wavelengths, %s, table %dx%dx%d built on the GPU (%s shaders)%s",
                  quality.colour.mode == ColourMode::kRgb ? "rgb" : "spectral", report.wavelengths,
                  multiple ? "multiple scattering" : "single scattering", report.table_mu_size,
                  report.table_r_size, report.bands,
                  report.table_compute_shader ? "compute" : "fragment", depth_note.c_str());
    out.summary = summary;
    return out;
  }

 private:
  // One GL context, the tool's GL and one renderer for every render of this
  // backend object (a sweep's points), so that the renderer's tables are
  // rebuilt only when what they depend on changes. Members are destroyed in
  // reverse order: the renderer first, while its context still exists.
  struct Session {
    atmosphere::HeadlessContext context;
    EngineGl gl;
    atmosphere::SkyRenderer renderer;
  };

  // The session, made on the first render; its context made current.
  Result<Session*> open_session() {
    using namespace atmosphere;  // NOLINT
    if (session_) {
      if (Status s = session_->context.make_current(); !s) return Error{s.message()};
      return &*session_;
    }
    Result<HeadlessContext> context = HeadlessContext::create();
    if (!context) return Error{context.message()};
    const GlProcLoader loader = context->loader();
    // The tool's GL and the renderer's are loaded separately, as an engine's
    // and a library's are.
    Result<EngineGl> gl = EngineGl::load(loader);
    if (!gl) return Error{gl.message()};
    Result<SkyRenderer> renderer = SkyRenderer::create(loader);
    if (!renderer) return Error{renderer.message()};
    session_.emplace(
        Session{std::move(context).value(), std::move(gl).value(), std::move(renderer).value()});
    return &*session_;
  }

 public:
  ~GpuBackend() override {
    // The renderer's GL objects are deleted with its context current.
    if (session_) (void)session_->context.make_current();
  }

 private:
  std::optional<Session> session_;
  int view_samples_ = atmosphere::DrawOptions{}.view_samples;
  std::string colour_ = "spectral";
  bool shadow_march_ = false;
};

const BackendRegistration kGpu{"gpu", "OpenGL 3.3 sky shader on OSMesa (llvmpipe), the default",
                               100, [] { return std::make_unique<GpuBackend>(); }};

}  // namespace
}  // namespace atmosphere_render
