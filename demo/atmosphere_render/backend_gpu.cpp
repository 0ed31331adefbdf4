// The GPU backend (the default): the library's SkyRenderer (GLSL 3.30 sky shader
// with the transmittance table) on an OSMesa context, read back as floats. The
// PNG is encoded from those floats by colour.h (as for every backend), so a PNG
// and a PFM of the same view always agree; the shader's own tone-mapped output
// matches it to +-1 of 255 (tests/test_gpu_context.cpp).
//
// A scene is drawn as an engine draws one, through the library's public API
// only: the tool's own GL objects (engine_gl.h) in the context, then the
// renderer's sky and composite passes over them.
//  - --scene demo: the geometry into a framebuffer with an RGBA32F colour and a
//    depth texture (reversed Z with an infinite far plane and a 32-bit float
//    depth where the context has glClipControl, else OpenGL's standard depth),
//    the sky where the depth is at the far plane (draw(SceneView)), then the
//    aerial perspective and fog over the geometry (composite(SceneView) into a
//    second framebuffer holding only the colour, reading the depth texture).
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
#include "backend.h"
#include "cli_common.h"
#include "engine_gl.h"
#include "scene_camera.h"

namespace atmosphere_render {
namespace {

using atmosphere::Error;
using atmosphere::Image;
using atmosphere::Result;
using atmosphere::Status;

// What every frame needs: the tool's GL, the renderer and the pass options.
struct Frame {
  const EngineGl& gl;
  atmosphere::SkyRenderer& renderer;
  const atmosphere::SkyView& view;
  atmosphere::DrawOptions draw;
  atmosphere::CompositeOptions composite;
  atmosphere::Viewport viewport() const { return {0, 0, view.camera.width, view.camera.height}; }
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
  f.gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  clear_colour(f.gl, framebuffer, glm::vec4(glm::vec3(scene.colour), 0.0f));
  f.gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const atmosphere::CompositeTarget composite{framebuffer, f.viewport(), distance->get(),
                                              atmosphere::SceneDepth::kDistanceTexture};
  if (Status s = f.renderer.composite(f.view, composite, f.composite); !s) {
    return Error{s.message()};
  }
  return read_colour(f.gl, framebuffer, f.view.camera.width, f.view.camera.height);
}

// glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) for the frame, restored after.
class ZeroToOneClipScope {
 public:
  explicit ZeroToOneClipScope(const EngineGl& gl) : gl_(gl) {
    gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  }
  ~ZeroToOneClipScope() { gl_.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE); }
  ZeroToOneClipScope(const ZeroToOneClipScope&) = delete;
  ZeroToOneClipScope& operator=(const ZeroToOneClipScope&) = delete;

 private:
  const EngineGl& gl_;
};

// Reversed Z where the context can map NDC z in [0, 1] to the depth range.
bool uses_reversed_z(const EngineGl& gl) { return gl.ClipControl != nullptr; }

Result<Image> render_demo_scene(const Frame& f, const DemoScene& scene) {
  const EngineGl& gl = f.gl;
  const bool reversed_z = uses_reversed_z(gl);
  const atmosphere::SceneView scene_view =
      perspective_scene_view(f.view, reversed_z ? atmosphere::DepthConvention::kReversedZ
                                                : atmosphere::DepthConvention::kStandard);
  const int width = f.view.camera.width;
  const int height = f.view.camera.height;

  Result<ColourTarget> target = make_colour_target(f);
  if (!target) return Error{target.message()};
  Result<GlObject> depth =
      make_texture(gl, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, width, height);
  if (!depth) return Error{depth.message()};
  // The geometry and the sky go into colour + depth; the composite reads the
  // depth texture, so it writes through a framebuffer without it.
  Result<GlObject> scene_framebuffer = make_framebuffer(gl, target->texture.get(), depth->get());
  if (!scene_framebuffer) return Error{scene_framebuffer.message()};
  Result<GeometryPass> geometry = GeometryPass::create(gl, scene);
  if (!geometry) return Error{geometry.message()};

  std::optional<ZeroToOneClipScope> clip;
  if (reversed_z) clip.emplace(gl);
  const GLuint framebuffer = scene_framebuffer->get();
  const float far_depth = reversed_z ? 0.0f : 1.0f;
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl.Viewport(0, 0, width, height);
  const glm::vec4 black(0.0f);
  gl.ClearBufferfv(GL_COLOR, 0, &black[0]);
  gl.DepthMask(GL_TRUE);
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(reversed_z ? GL_GREATER : GL_LESS);
  geometry->draw(scene_view.projection * scene_view.view);
  gl.Disable(GL_DEPTH_TEST);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);

  if (Status s = f.renderer.draw(scene_view, {framebuffer, f.viewport()}, f.draw); !s) {
    return Error{s.message()};
  }
  const atmosphere::CompositeTarget composite{target->framebuffer.get(), f.viewport(), depth->get(),
                                              atmosphere::SceneDepth::kDepthTexture};
  if (Status s = f.renderer.composite(scene_view, composite, f.composite); !s) {
    return Error{s.message()};
  }
  return read_colour(gl, target->framebuffer.get(), width, height);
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
    Status s = check_int_range("--gpu-view-samples", view_samples_, 1, 1024);
    if (s && options.wavelengths) {
      s = check_int_range("--wavelengths", *options.wavelengths, 1,
                          atmosphere::ColourSettings::kMaxWavelengths);
    }
    return s;
  }

  Result<RenderOutput> render(const atmosphere::AtmosphereParams& params,
                              const atmosphere::SkyView& view,
                              const RenderOptions& options) override {
    using namespace atmosphere;  // NOLINT
    Result<HeadlessContext> context = HeadlessContext::create();
    if (!context) return Error{context.message()};
    const GlProcLoader loader = context->loader();
    // The tool's GL and the renderer's are loaded separately, as an engine's
    // and a library's are.
    const Result<EngineGl> gl = EngineGl::load(loader);
    if (!gl) return Error{gl.message()};
    Result<SkyRenderer> renderer = SkyRenderer::create(loader);
    if (!renderer) return Error{renderer.message()};
    if (Status s = renderer.value().set_atmosphere(params); !s) return Error{s.message()};
    const ColourSettings colour = colour_ == "rgb"
                                      ? ColourSettings::rgb()
                                      : ColourSettings::spectral(options.wavelengths.value_or(
                                            ColourSettings::kDefaultSpectralWavelengths));
    if (Status s = renderer.value().set_colour(colour); !s) return Error{s.message()};
    const ShadowMode shadow =
        shadow_march_ ? ShadowMode::kShadowMarch : ShadowMode::kTransmittanceTable;
    Frame frame{gl.value(), renderer.value(), view, {}, {}};
    frame.draw.exposure = options.exposure;
    frame.draw.view_samples = view_samples_;
    frame.draw.shadow = shadow;
    frame.composite.view_samples = view_samples_;
    frame.composite.shadow = shadow;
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
      case RenderScene::Kind::kDemo:
        image = render_demo_scene(frame, *options.scene.demo);
        depth_note = uses_reversed_z(gl.value()) ? ", reversed-Z float depth" : ", standard depth";
        break;
    }
    if (!image) return Error{image.message()};
    out.image = std::move(image).value();
    // The table's figures stay in every report after its build.
    const RenderReport report = renderer->last_report();
    if (options.progress) options.progress(1.0);
    char summary[200];
    // The table is built on the GPU, asynchronously: the report's time is
    // the passes' issue, not their run (bench_gpu_tables times that).
    std::snprintf(summary, sizeof summary,
                  "%s, %d wavelengths, table %dx%dx%d built on the GPU (%s shaders)%s",
                  colour_ == "rgb" ? "rgb" : "spectral", report.wavelengths, report.table_mu_size,
                  report.table_r_size, report.bands,
                  report.table_compute_shader ? "compute" : "fragment", depth_note.c_str());
    out.summary = summary;
    return out;
  }

 private:
  int view_samples_ = atmosphere::DrawOptions{}.view_samples;
  std::string colour_ = "spectral";
  bool shadow_march_ = false;
};

const BackendRegistration kGpu{"gpu", "OpenGL 3.3 sky shader on OSMesa (llvmpipe), the default",
                               100, [] { return std::make_unique<GpuBackend>(); }};

}  // namespace
}  // namespace atmosphere_render
