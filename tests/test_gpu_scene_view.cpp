// The engine's camera (SceneView) on the GPU: the sky drawn from view and
// projection matrices equals the sky of the same camera.h perspective camera;
// reversed-Z and standard depth buffers of the same scene composite to the same
// image; so do a +z-up and a +y-up world, and a planet given by its centre
// instead of the camera's altitude; and the sky is drawn only where the depth
// buffer holds no geometry.
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/headless.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/scene_view.h"
#include "atmosphere/units.h"
#include "gl/core/gl_api.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::make_view;
using testing::shared_context;

constexpr int kWidth = 40;
constexpr int kHeight = 24;
constexpr double kNear = 1.0;   // m
constexpr double kFar = 1.0e5;  // m (the standard projection's far plane)

const gl::GlApi& gl() {
  static const gl::GlApi api = gl::GlApi::load(shared_context().loader()).value();
  shared_context();
  return api;
}

// The camera.h perspective camera of `sky` as an engine's matrices in a +z-up
// world (scene_view.h's perspective_scene_view).
SceneView scene_view_of(const SkyView& sky, DepthConvention depth) {
  return perspective_scene_view(sky, depth, kNear, kFar);
}

// The same camera and sun in a +y-up world: world coordinates rotated by R
// (z -> y), so the view matrix is V R^-1 and the sun R sun.
SceneView y_up(const SceneView& z_up) {
  const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), -0.5 * kPi, glm::dvec3(1.0, 0.0, 0.0));
  SceneView v = z_up;
  v.view = z_up.view * glm::inverse(r);
  v.sun_direction = glm::dvec3(r * glm::dvec4(z_up.sun_direction, 0.0));
  v.up = UpAxis::kPositiveY;
  return v;
}

SkyView test_camera() {
  SkyView sky = make_view(CameraModel::kPerspective, kWidth, kHeight, 300.0, 8.0, 40.0);
  sky.camera.fov_rad = radians(80.0);
  sky.camera.yaw_rad = radians(20.0);
  sky.camera.pitch_rad = radians(-5.0);
  return sky;
}

// The scene: every pixel's point at a distance that grows down the image, from
// 200 m to ~20 km (a test pattern: distances, not geometry).
double scene_distance(int y) { return 200.0 * std::pow(1.2, y); }

// The window depth of each pixel's scene point under `view`'s projection (its
// distance in world units: metres over metres_per_unit), rows from the bottom
// (as GL stores them).
std::vector<float> depth_of_scene(const SceneView& view) {
  const glm::dmat4 inverse_projection = glm::inverse(view.projection);
  const double near_ndc = view.depth == DepthConvention::kReversedZ ? 1.0 : -1.0;
  std::vector<float> depth;
  for (int row = 0; row < kHeight; ++row) {
    const int y = kHeight - 1 - row;  // image row from the top
    for (int x = 0; x < kWidth; ++x) {
      const glm::dvec2 ndc(2.0 * (x + 0.5) / kWidth - 1.0, 1.0 - 2.0 * (y + 0.5) / kHeight);
      const glm::dvec4 p = inverse_projection * glm::dvec4(ndc, near_ndc, 1.0);
      const glm::dvec3 point =
          glm::normalize(glm::dvec3(p) / p.w) * (scene_distance(y) / view.metres_per_unit);
      const glm::dvec4 clip = view.projection * glm::dvec4(point, 1.0);
      const double z = clip.z / clip.w;
      depth.push_back(
          static_cast<float>(view.depth == DepthConvention::kReversedZ ? z : 0.5 * z + 0.5));
    }
  }
  return depth;
}

// A colour target cleared to `colour`, a GL_DEPTH_COMPONENT32F texture holding
// `depth`, and a framebuffer with both (for the sky pass's depth test).
struct SceneTargets {
  OffscreenTarget colour;
  GLuint depth_texture = 0;
  GLuint framebuffer_with_depth = 0;

  SceneTargets(OffscreenTarget target, const std::vector<float>& depth, float clear)
      : colour(std::move(target)) {
    const gl::GlApi& g = gl();
    colour.clear(clear);
    g.GenTextures(1, &depth_texture);
    g.BindTexture(GL_TEXTURE_2D, depth_texture);
    g.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    g.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, kWidth, kHeight, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, depth.data());
    g.BindTexture(GL_TEXTURE_2D, 0);
    g.GenFramebuffers(1, &framebuffer_with_depth);
    g.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_with_depth);
    g.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                           colour.colour_texture(), 0);
    g.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_texture, 0);
    EXPECT_EQ(g.CheckFramebufferStatus(GL_FRAMEBUFFER),
              static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    g.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  ~SceneTargets() {
    gl().DeleteFramebuffers(1, &framebuffer_with_depth);
    gl().DeleteTextures(1, &depth_texture);
  }
  SceneTargets(const SceneTargets&) = delete;
  SceneTargets& operator=(const SceneTargets&) = delete;
};

// Composites the scene (grey, cd m^-2) under `view` with its depth buffer.
Image composite_scene(SkyRenderer& renderer, const SceneView& view) {
  SceneTargets t(OffscreenTarget::create(shared_context().loader(), kWidth, kHeight).value(),
                 depth_of_scene(view), 1500.0f);
  const CompositeTarget target{
      t.colour.framebuffer(), {0, 0, kWidth, kHeight}, t.depth_texture, SceneDepth::kDepthTexture};
  EXPECT_TRUE(renderer.composite(view, target).ok());
  return t.colour.read().value();
}

// The largest relative difference of two images' colour channels (plus an
// absolute floor of 1e-3 cd m^-2).
double max_relative_difference(const Image& a, const Image& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(a.pixels[i][c] - b.pixels[i][c]);
      worst = std::max(worst, d / (std::abs(b.pixels[i][c]) + 1e-3));
    }
  }
  return worst;
}

SkyRenderer make_renderer() {
  SkyRenderer r = SkyRenderer::create(shared_context().loader()).value();
  AtmosphereParams params = earth_preset();
  params.fog = FogParams{};
  params.fog->mode = FogMode::kMedium;
  params.fog->extinction_per_m = SpectrumSpec::constant(4e-4);
  params.fog->density = DensityProfile::exponential(400.0);
  params.fog->ambient_radiance = SpectrumSpec::constant(0.01);
  EXPECT_TRUE(r.set_atmosphere(params).ok());
  return r;
}

// A pixel's view direction from the matrices (the near plane's point, inverse
// projection, inverse view) and from camera.h's angles differ by float rounding
// (~1e-7 rad); the sky changes by far less than 1e-5 over that, away from the
// sun disk's edge (drawn without it here).
TEST(GpuSceneView, MatricesDrawTheSkyOfTheSameCamera) {
  SkyRenderer renderer = make_renderer();
  const SkyView sky = test_camera();
  DrawOptions options;
  options.sun_disk = false;
  Result<Image> from_angles = testing::render_view(renderer, sky, options);
  ASSERT_TRUE(from_angles.ok()) << from_angles.message();
  for (DepthConvention depth : {DepthConvention::kStandard, DepthConvention::kReversedZ}) {
    Result<OffscreenTarget> target =
        OffscreenTarget::create(shared_context().loader(), kWidth, kHeight);
    ASSERT_TRUE(target.ok());
    target->clear(0.0f);
    ASSERT_TRUE(renderer.draw(scene_view_of(sky, depth), target->draw_target(), options).ok());
    const Image from_matrices = target->read().value();
    EXPECT_LT(max_relative_difference(from_matrices, *from_angles), 1e-5);
  }
}

// The largest relative error of the distances a depth buffer of `view` decodes
// to: its float depths (depth_of_scene), unprojected in double.
double worst_decoded_distance_error(const SceneView& view) {
  const std::vector<float> depth = depth_of_scene(view);
  const glm::dmat4 inverse_projection = glm::inverse(view.projection);
  double worst = 0.0;
  for (int row = 0; row < kHeight; ++row) {
    const int y = kHeight - 1 - row;
    for (int x = 0; x < kWidth; ++x) {
      const double d = depth[static_cast<size_t>(row * kWidth + x)];
      const double z = view.depth == DepthConvention::kReversedZ ? d : 2.0 * d - 1.0;
      const glm::dvec2 ndc(2.0 * (x + 0.5) / kWidth - 1.0, 1.0 - 2.0 * (y + 0.5) / kHeight);
      const glm::dvec4 p = inverse_projection * glm::dvec4(ndc, z, 1.0);
      const double decoded = glm::length(glm::dvec3(p) / p.w) * view.metres_per_unit;
      worst = std::max(worst, std::abs(decoded - scene_distance(y)) / scene_distance(y));
    }
  }
  return worst;
}

// The two depth buffers hold the same scene, but the standard one quantises it
// coarsely far away (a float depth step near 1 moves a point at distance z by
// z^2 / near 2^-23: 10 m at 13 km, 8e-4 of it), the reversed one hardly at all.
// The composite C(d) moves by |dC/d ln d| times that relative error: bounded by
// the image's own steepest change between rows (1.2x apart in distance) over
// ln 1.2, plus the marches' float noise (1e-5, GpuShaderFunctions).
TEST(GpuSceneView, ReversedZAndStandardDepthGiveTheSameImage) {
  SkyRenderer renderer = make_renderer();
  const SkyView sky = test_camera();
  const SceneView standard_view = scene_view_of(sky, DepthConvention::kStandard);
  const SceneView reversed_view = scene_view_of(sky, DepthConvention::kReversedZ);
  const Image standard = composite_scene(renderer, standard_view);
  const Image reversed = composite_scene(renderer, reversed_view);
  double steepest = 0.0;  // relative change per unit of ln(distance)
  for (int y = 0; y + 1 < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double a = reversed.at(x, y)[c];
        const double b = reversed.at(x, y + 1)[c];
        steepest = std::max(steepest, std::abs(b - a) / std::min(a, b) / std::log(1.2));
      }
    }
  }
  const double error =
      worst_decoded_distance_error(standard_view) + worst_decoded_distance_error(reversed_view);
  const double bound = steepest * error + 1e-5;
  std::printf("decoded distances: worst relative error %.2e; bound %.2e\n", error, bound);
  EXPECT_LT(max_relative_difference(reversed, standard), bound);
  // And the composite did something: the far rows are well hazed.
  EXPECT_GT(std::abs(standard.at(kWidth / 2, kHeight - 1).x - 1500.0f), 100.0f);
}

// Rotating the world (and its sun) changes the matrices' float roundings only.
TEST(GpuSceneView, YUpAndZUpWorldsGiveTheSameImage) {
  SkyRenderer renderer = make_renderer();
  const SceneView z_up = scene_view_of(test_camera(), DepthConvention::kReversedZ);
  const SceneView y_upped = y_up(z_up);
  EXPECT_LT(
      max_relative_difference(composite_scene(renderer, y_upped), composite_scene(renderer, z_up)),
      2e-5);
  DrawOptions options;
  options.sun_disk = false;
  Result<OffscreenTarget> a = OffscreenTarget::create(shared_context().loader(), kWidth, kHeight);
  Result<OffscreenTarget> b = OffscreenTarget::create(shared_context().loader(), kWidth, kHeight);
  ASSERT_TRUE(renderer.draw(z_up, a->draw_target(), options).ok());
  ASSERT_TRUE(renderer.draw(y_upped, b->draw_target(), options).ok());
  EXPECT_LT(max_relative_difference(b->read().value(), a->read().value()), 1e-5);
}

// The planet's centre straight below the camera, given in world units of 10 cm
// (the scene's points then 10x farther in world units), is the camera-altitude
// form of the same view in metres. The camera's altitude is then |camera -
// centre| - radius, in double: exact to ~1e-9 m; the rest is float rounding.
TEST(GpuSceneView, PlanetCentreAndWorldUnitsAgreeWithCameraAltitude) {
  SkyRenderer renderer = make_renderer();
  const SkyView sky = test_camera();
  const SceneView by_altitude = scene_view_of(sky, DepthConvention::kReversedZ);
  SceneView by_centre = by_altitude;
  by_centre.metres_per_unit = 0.1;
  const glm::dvec3 camera = camera_world_position(by_centre);  // world units
  by_centre.planet_centre = camera - glm::dvec3(0.0, 0.0,
                                                (earth_preset().bottom_radius_m + sky.altitude_m) /
                                                    by_centre.metres_per_unit);
  EXPECT_LT(max_relative_difference(composite_scene(renderer, by_centre),
                                    composite_scene(renderer, by_altitude)),
            2e-5);
}

// With a depth buffer of geometry (the left half of the image at depth 0.5,
// the right half at the far plane), the sky pass draws only the right half, and
// the composite changes only the left.
TEST(GpuSceneView, SkyOnlyWhereTheDepthIsFarAndCompositeOnlyOnGeometry) {
  SkyRenderer renderer = make_renderer();
  const SkyView sky = test_camera();
  for (DepthConvention depth : {DepthConvention::kStandard, DepthConvention::kReversedZ}) {
    const SceneView view = scene_view_of(sky, depth);
    const float far = depth == DepthConvention::kReversedZ ? 0.0f : 1.0f;
    std::vector<float> values;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) values.push_back(x < kWidth / 2 ? 0.5f : far);
    }
    SceneTargets t(OffscreenTarget::create(shared_context().loader(), kWidth, kHeight).value(),
                   values, 7.0f);
    // Reversed Z is drawn as an engine draws it, with clip control's [0, 1] NDC
    // depth (OpenGL 4.5, which llvmpipe has).
    const auto clip_control =
        reinterpret_cast<PFNGLCLIPCONTROLPROC>(shared_context().loader()("glClipControl"));
    ASSERT_NE(clip_control, nullptr);
    const bool reversed = depth == DepthConvention::kReversedZ;
    if (reversed) clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    const Status drawn = renderer.draw(view, {t.framebuffer_with_depth, {0, 0, kWidth, kHeight}});
    if (reversed) clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    ASSERT_TRUE(drawn.ok()) << drawn.message();
    const Image after_sky = t.colour.read().value();
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const glm::vec4 p = after_sky.at(x, y);
        if (x < kWidth / 2) {
          EXPECT_EQ(p, glm::vec4(7.0f)) << "geometry pixel " << x << "," << y;
        } else {
          EXPECT_NE(p.x, 7.0f) << "sky pixel " << x << "," << y;
        }
      }
    }
    const CompositeTarget target{t.colour.framebuffer(),
                                 {0, 0, kWidth, kHeight},
                                 t.depth_texture,
                                 SceneDepth::kDepthTexture};
    ASSERT_TRUE(renderer.composite(view, target).ok());
    const Image after_composite = t.colour.read().value();
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        if (x < kWidth / 2) {
          EXPECT_NE(after_composite.at(x, y).x, 7.0f) << "geometry pixel " << x << "," << y;
          EXPECT_EQ(after_composite.at(x, y).w, 7.0f) << "the destination's alpha is kept";
        } else {
          EXPECT_EQ(after_composite.at(x, y), after_sky.at(x, y)) << "sky pixel " << x << "," << y;
        }
      }
    }
  }
}

}  // namespace
}  // namespace atmosphere
