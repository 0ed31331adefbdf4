// The GL state contract (renderer.h, "GL state"), for every public entry point
// of SkyRenderer: with the caller's state as hostile as it gets (CallersGlState:
// non-default everything, the caller's objects bound on the renderer's texture
// units, binding points and image unit), each call, and each table build it
// triggers, leaves the whole snapshot (GlStateSnapshot) as it was, and the
// image it draws does not depend on that state.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/headless.h"
#include "atmosphere/renderer.h"
#include "gl/core/gl_api.h"
#include "support/callers_gl_state.h"
#include "support/gl_state_snapshot.h"
#include "support/gl_test_functions.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::CallersGlState;
using testing::GlStateSnapshot;
using testing::GlTestFunctions;
using testing::make_view;

constexpr int kSize = 24;  // pixels, square targets

SkyView fisheye() { return make_view(CameraModel::kFisheye, kSize, kSize, 1.0, 30.0, 20.0); }

SceneView scene_view(DepthConvention depth) {
  SkyView sky = make_view(CameraModel::kPerspective, kSize, kSize, 100.0, 20.0, 30.0);
  return perspective_scene_view(sky, depth, 1.0, 1e5);
}

// The value, or the test binary aborts with the error (a GPU test needs it).
template <typename T>
T or_abort(Result<T> result, const char* what) {
  if (!result) {
    std::fprintf(stderr, "%s: %s\n", what, result.message().c_str());
    std::abort();
  }
  return std::move(result).value();
}

// A fresh OSMesa context (so that the test's state leaves no trace in the
// shared one), the GL functions, the targets the renderer draws into and the
// scene textures the composite reads: made with the context's default state.
struct ContractFixture {
  HeadlessContext context = or_abort(HeadlessContext::create(), "OSMesa context");
  gl::GlApi gl = or_abort(gl::GlApi::load(context.loader()), "GL functions");
  GlTestFunctions more = or_abort(GlTestFunctions::load(context.loader()), "GL test functions");
  OffscreenTarget target =
      or_abort(OffscreenTarget::create(context.loader(), kSize, kSize), "target");
  GLuint depth_texture = 0;     // standard depth, 0.999 everywhere
  GLuint distance_texture = 0;  // 2 km everywhere

  ContractFixture() {
    target.clear(0.0f);
    const std::vector<float> depth(kSize * kSize, 0.999f);
    const std::vector<float> distance(kSize * kSize, 2000.0f);
    gl.GenTextures(1, &depth_texture);
    gl.BindTexture(GL_TEXTURE_2D, depth_texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, kSize, kSize, 0, GL_DEPTH_COMPONENT,
                  GL_FLOAT, depth.data());
    gl.GenTextures(1, &distance_texture);
    gl.BindTexture(GL_TEXTURE_2D, distance_texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, kSize, kSize, 0, GL_RED, GL_FLOAT, distance.data());
    gl.BindTexture(GL_TEXTURE_2D, 0);
  }
  ~ContractFixture() {
    gl.DeleteTextures(1, &depth_texture);
    gl.DeleteTextures(1, &distance_texture);
  }
  ContractFixture(const ContractFixture&) = delete;
  ContractFixture& operator=(const ContractFixture&) = delete;

  CompositeTarget composite_target(SceneDepth scene) const {
    return {target.framebuffer(),
            {0, 0, kSize, kSize},
            scene == SceneDepth::kDepthTexture ? depth_texture : distance_texture,
            scene};
  }
};

// Every entry point, each table build (first builds and rebuilds) and the
// destructor, on both table paths and in both colour modes.
TEST(GpuStateContract, EveryEntryPointLeavesTheCallersStateAsItWas) {
  ContractFixture f;
  CallersGlState callers(f.gl, f.more);
  for (TableBuild build : {TableBuild::kComputeShader, TableBuild::kFragmentShader}) {
    for (const ColourSettings& colour : {ColourSettings::rgb(), ColourSettings::spectral(4)}) {
      const std::string path =
          std::string(build == TableBuild::kComputeShader ? "compute" : "fragment") + " tables, " +
          (colour.mode == ColourMode::kRgb ? "rgb" : "spectral");
      callers.apply();
      const GlStateSnapshot expected = GlStateSnapshot::capture(f.gl);
      ASSERT_EQ(f.gl.GetError(), static_cast<GLenum>(GL_NO_ERROR)) << path;
      auto check = [&](const std::string& step, const std::function<Status()>& call) {
        const Status s = call();
        EXPECT_TRUE(s.ok()) << path << ", " << step << ": " << s.message();
        EXPECT_EQ(f.gl.GetError(), static_cast<GLenum>(GL_NO_ERROR)) << path << ", " << step;
        EXPECT_EQ(expected.diff(GlStateSnapshot::capture(f.gl)), "") << path << ", " << step;
      };

      RendererOptions options;  // units 0..4, uniform bindings 0..1, image unit 0
      options.table_build = build;
      std::optional<SkyRenderer> renderer;
      check("create", [&]() -> Status {
        Result<SkyRenderer> created = SkyRenderer::create(f.context.loader(), options);
        if (!created) return Error{created.message()};
        renderer.emplace(std::move(created).value());
        return {};
      });
      ASSERT_TRUE(renderer.has_value());
      SkyRenderer& r = *renderer;
      check("set_quality", [&] { return r.set_quality(testing::small_tables_quality()); });
      check("set_colour", [&] { return r.set_colour(colour); });
      check("set_atmosphere", [&] { return r.set_atmosphere(earth_hazy_preset()); });
      check("prepare (transmittance table, colour fit, multiple-scattering table)",
            [&] { return r.prepare(); });
      EXPECT_TRUE(r.last_report().table_built && r.last_report().multiple_scattering_built)
          << path << ": " << r.last_report().summary();
      EXPECT_EQ(r.last_report().colour_fit_built, colour.mode == ColourMode::kRgb) << path;

      const DrawTarget draw_target = f.target.draw_target();
      check("draw(SkyView) (sky-view table)", [&] { return r.draw(fisheye(), draw_target); });
      EXPECT_TRUE(r.last_report().sky_view_built && r.last_report().program_built) << path;
      check("draw(SkyView) again", [&] { return r.draw(fisheye(), draw_target); });
      DrawOptions marched = testing::single_scattering_draw();
      marched.shadow = ShadowMode::kShadowMarch;
      marched.output = OutputMode::kToneMappedSrgb;
      check("draw(SkyView), shadow march, single scattering",
            [&] { return r.draw(fisheye(), draw_target, marched); });
      EXPECT_FALSE(r.last_report().sky_view_used) << path;
      check("draw(SceneView), standard depth",
            [&] { return r.draw(scene_view(DepthConvention::kStandard), draw_target); });
      check("draw(SceneView), reversed Z",
            [&] { return r.draw(scene_view(DepthConvention::kReversedZ), draw_target); });

      check("composite(SceneView) (aerial-perspective volume)", [&] {
        return r.composite(scene_view(DepthConvention::kStandard),
                           f.composite_target(SceneDepth::kDepthTexture));
      });
      EXPECT_TRUE(r.last_report().aerial_volume_built) << path << ": " << r.last_report().summary();
      CompositeOptions per_pixel;
      per_pixel.shadow = ShadowMode::kShadowMarch;
      check("composite(SceneView), per-pixel march", [&] {
        return r.composite(scene_view(DepthConvention::kStandard),
                           f.composite_target(SceneDepth::kDepthTexture), per_pixel);
      });
      EXPECT_FALSE(r.last_report().aerial_volume_used) << path;
      check("composite(SkyView) (distance texture)", [&] {
        return r.composite(fisheye(), f.composite_target(SceneDepth::kDistanceTexture));
      });

      // An atmosphere with a GL fog and a fog medium: everything rebuilt.
      AtmosphereParams foggy = earth_preset();
      foggy.fog = FogParams{};
      foggy.fog->mode = FogMode::kMedium;
      foggy.fog->extinction_per_m = SpectrumSpec::constant(1e-4);
      check("set_atmosphere (fog medium)", [&] { return r.set_atmosphere(foggy); });
      check("draw(SkyView), everything rebuilt", [&] { return r.draw(fisheye(), draw_target); });
      EXPECT_TRUE(r.last_report().table_built) << path;
      check("composite(SkyView), fog medium", [&] {
        return r.composite(fisheye(), f.composite_target(SceneDepth::kDistanceTexture));
      });
      QualitySettings other = testing::small_tables_quality();
      other.transmittance_width = 16;
      other.multiple_scattering_width = 4;
      other.sky_view_width = 16;
      check("set_quality (other table sizes)", [&] { return r.set_quality(other); });
      check("draw(SceneView), tables reallocated",
            [&] { return r.draw(scene_view(DepthConvention::kStandard), draw_target); });
      check("destructor", [&]() -> Status {
        renderer.reset();
        return {};
      });
    }
  }
  // The target holds what the draws wrote and the caller's framebuffer
  // nothing (the renderer drew where it was told, not where the caller had
  // bound).
  callers.reset();
  Result<Image> drawn = f.target.read();
  ASSERT_TRUE(drawn.ok());
  EXPECT_GT(drawn->at(kSize / 2, kSize / 2).z, 0.0f);
}

// A moved-from renderer's calls and destruction, and a move assignment over a
// live renderer, keep the contract too (the moved-to renderer draws on).
TEST(GpuStateContract, MovedRenderersKeepTheContract) {
  ContractFixture f;
  CallersGlState callers(f.gl, f.more);
  Result<SkyRenderer> a = SkyRenderer::create(f.context.loader());
  Result<SkyRenderer> b = SkyRenderer::create(f.context.loader());
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(a->set_quality(testing::small_tables_quality()).ok() &&
              b->set_quality(testing::small_tables_quality()).ok());
  callers.apply();
  const GlStateSnapshot expected = GlStateSnapshot::capture(f.gl);
  ASSERT_TRUE(a->draw(fisheye(), f.target.draw_target()).ok());
  ASSERT_TRUE(b->draw(fisheye(), f.target.draw_target()).ok());
  SkyRenderer moved(std::move(a.value()));
  ASSERT_TRUE(moved.draw(fisheye(), f.target.draw_target()).ok());
  moved = std::move(b.value());  // destroys the first renderer's objects
  EXPECT_EQ(expected.diff(GlStateSnapshot::capture(f.gl)), "") << "after the move assignment";
  ASSERT_TRUE(moved.draw(fisheye(), f.target.draw_target()).ok());
  EXPECT_FALSE(moved.last_report().table_built);
  a = Error{"released"};
  b = Error{"released"};
  EXPECT_EQ(f.gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(expected.diff(GlStateSnapshot::capture(f.gl)), "") << "after the moved-from went";
}

// What the renderer writes does not depend on the caller's state: the same
// sky and composite, bit for bit, with a fresh context's state and with
// CallersGlState's (the renderer sets what its passes need: renderer.h).
TEST(GpuStateContract, OutputDoesNotDependOnTheCallersState) {
  ContractFixture f;
  CallersGlState callers(f.gl, f.more);
  Result<SkyRenderer> renderer = SkyRenderer::create(f.context.loader());
  ASSERT_TRUE(renderer.ok());
  ASSERT_TRUE(renderer->set_quality(testing::small_tables_quality()).ok());
  auto render = [&](bool hostile) -> Image {
    callers.reset();
    f.target.clear(0.5f);
    if (hostile) callers.apply();
    EXPECT_TRUE(renderer->draw(fisheye(), f.target.draw_target()).ok());
    EXPECT_TRUE(
        renderer->composite(fisheye(), f.composite_target(SceneDepth::kDistanceTexture)).ok());
    EXPECT_TRUE(
        renderer->draw(scene_view(DepthConvention::kStandard), f.target.draw_target()).ok());
    callers.reset();
    Result<Image> image = f.target.read();
    EXPECT_TRUE(image.ok());
    return image.ok() ? *image : Image{};
  };
  const Image plain = render(false);
  const Image hostile = render(true);
  ASSERT_EQ(plain.pixels.size(), hostile.pixels.size());
  int differing = 0;
  for (size_t i = 0; i < plain.pixels.size(); ++i)
    differing += plain.pixels[i] != hostile.pixels[i];
  EXPECT_EQ(differing, 0) << "of " << plain.pixels.size() << " pixels";
}

}  // namespace
}  // namespace atmosphere
