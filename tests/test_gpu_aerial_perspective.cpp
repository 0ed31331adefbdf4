// Aerial perspective on the GPU (the composite pass, default CompositeOptions
// but single scattering, as the reference,
// 24-wavelength spectral mode) against the double-precision reference (48
// wavelengths, default quadrature), on the test scene: every pixel's scene point
// at a distance of 100 m, 1, 10 or 50 km along its view ray, of a grey linear
// sRGB colour, with the sun at 2, 10 and 45 degrees and the camera on the ground
// (1 m), at 1 km and at 10 km (an equirect view, so rays in every direction,
// into the ground too), without fog and through a height fog
// (presets/fog/height-fog.json). The targets bound each view: mean
// relative error of the composited luminance <= 1%, p99 <= 3%. The table of
// every view is printed (the numbers of the README).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "atmosphere/image_compare.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::composite_distance_scene;
using testing::make_view;
using testing::shared_context;

// A sunlit grey surface: about what a 20% grey wall in daylight shows.
const glm::dvec3 kSceneColour(2000.0, 2000.0, 2000.0);

struct Row {
  std::string fog;
  double altitude_m;
  double sun_deg;
  double distance_m;
  ImageDifference difference;
};

AtmosphereParams with_fog(bool fog) {
  AtmosphereParams p = earth_preset();
  if (fog) {
    p.fog =
        load_fog_file(std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog/height-fog.json").value();
  }
  return p;
}

const std::vector<Row>& suite() {
  static const std::vector<Row> rows = [] {
    std::vector<Row> out;
    std::printf("%-6s %7s %5s %8s | %7s %7s %7s\n", "fog", "alt_m", "sun", "dist_m", "mean%",
                "p99%", "max%");
    for (bool fog : {false, true}) {
      const AtmosphereParams params = with_fog(fog);
      const ReferenceIntegrator reference(params);
      Result<SkyRenderer> renderer = SkyRenderer::create(shared_context().loader());
      if (!renderer || !renderer.value().set_atmosphere(params)) {
        ADD_FAILURE() << renderer.message();
        return out;
      }
      for (double altitude : {1.0, 1000.0, 10000.0}) {
        for (double sun : {2.0, 10.0, 45.0}) {
          for (double distance : {100.0, 1000.0, 10000.0, 50000.0}) {
            const SkyView view = make_view(CameraModel::kEquirect, 32, 16, altitude, sun, 30.0);
            const Image expected =
                reference.render(view, nullptr, {}, [&](const glm::dvec3&, const glm::dvec3&) {
                  return std::optional<ScenePoint>(ScenePoint{distance, kSceneColour});
                });
            Result<Image> actual =
                composite_distance_scene(renderer.value(), view, distance, kSceneColour,
                                         testing::single_scattering_composite());
            if (!actual) {
              ADD_FAILURE() << actual.message();
              return out;
            }
            Row row{fog ? "height" : "none", altitude, sun, distance,
                    compare_images(*actual, expected)};
            std::printf("%-6s %7.0f %5.0f %8.0f | %7.3f %7.3f %7.3f\n", row.fog.c_str(), altitude,
                        sun, distance, 100 * row.difference.mean_relative_luminance_error,
                        100 * row.difference.p99_relative_luminance_error,
                        100 * row.difference.max_relative_luminance_error);
            out.push_back(row);
          }
        }
      }
    }
    std::fflush(stdout);
    return out;
  }();
  return rows;
}

TEST(GpuAerialPerspective, MeetsTheTargetsAgainstTheReference) {
  ASSERT_EQ(suite().size(), 2u * 3u * 3u * 4u);
  double worst_mean = 0.0;
  double worst_p99 = 0.0;
  for (const Row& row : suite()) {
    const std::string what = row.fog + " fog, camera at " + std::to_string(row.altitude_m) +
                             " m, sun " + std::to_string(row.sun_deg) + " deg, scene at " +
                             std::to_string(row.distance_m) + " m";
    EXPECT_EQ(row.difference.alpha_mismatches, 0) << what;
    EXPECT_LE(row.difference.mean_relative_luminance_error, 0.01) << what;
    EXPECT_LE(row.difference.p99_relative_luminance_error, 0.03) << what;
    worst_mean = std::max(worst_mean, row.difference.mean_relative_luminance_error);
    worst_p99 = std::max(worst_p99, row.difference.p99_relative_luminance_error);
  }
  std::printf("aerial perspective worst: mean %.3f%%, p99 %.3f%%\n", 100 * worst_mean,
              100 * worst_p99);
}

// The GL fog modes, applied last to the aerial perspective (f (T C + S) + (1 - f)
// C_fog), with the eye-plane depth of a perspective camera turned 30 degrees
// off the scene's... and the radial distance: the same targets, at 1 km and
// 10 km, camera at 1 km, sun at 10 degrees.
TEST(GpuAerialPerspective, GlFogModesMeetTheTargets) {
  const std::string fog_dir = std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog/";
  for (const char* file : {"linear.json", "exp.json", "exp2.json"}) {
    for (FogDistance distance_kind : {FogDistance::kEyePlane, FogDistance::kRadial}) {
      AtmosphereParams params = earth_preset();
      params.fog = load_fog_file(fog_dir + file).value();
      params.fog->distance = distance_kind;
      const ReferenceIntegrator reference(params);
      Result<SkyRenderer> renderer = SkyRenderer::create(shared_context().loader());
      ASSERT_TRUE(renderer.ok()) << renderer.message();
      ASSERT_TRUE(renderer.value().set_atmosphere(params).ok());
      // Inside the fogs' ranges (linear: 50 to 2000 m), where f is neither 0 nor 1.
      for (double distance : {300.0, 1500.0}) {
        SkyView view = make_view(CameraModel::kPerspective, 32, 16, 1000.0, 10.0, 30.0);
        view.camera.fov_rad = 1.5;
        view.camera.pitch_rad = -0.1;
        const Image expected =
            reference.render(view, nullptr, {}, [&](const glm::dvec3&, const glm::dvec3&) {
              return std::optional<ScenePoint>(ScenePoint{distance, kSceneColour});
            });
        Result<Image> actual = composite_distance_scene(
            renderer.value(), view, distance, kSceneColour, testing::single_scattering_composite());
        ASSERT_TRUE(actual.ok()) << actual.message();
        const ImageDifference d = compare_images(*actual, expected);
        char what[96];
        std::snprintf(what, sizeof what, "%s %s, scene at %.0f m", file,
                      distance_kind == FogDistance::kRadial ? "radial" : "eye-plane", distance);
        std::printf("%-36s mean %.3f%%, p99 %.3f%%\n", what, 100 * d.mean_relative_luminance_error,
                    100 * d.p99_relative_luminance_error);
        EXPECT_LE(d.mean_relative_luminance_error, 0.01) << what;
        EXPECT_LE(d.p99_relative_luminance_error, 0.03) << what;
      }
    }
  }
}

// Without the aerial perspective the composite is the fixed-function fog
// alone: f C + (1 - f) C_fog with f = exp(-density c), c the radial distance;
// float rounding only (the exp: 2 kEps, the blend: a few).
TEST(GpuAerialPerspective, WithoutAerialPerspectiveOnlyTheGlFogActs) {
  AtmosphereParams params = earth_preset();
  params.fog = load_fog_file(std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog/exp.json").value();
  Result<SkyRenderer> renderer = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(renderer.ok() && renderer.value().set_atmosphere(params).ok());
  CompositeOptions options;
  options.aerial_perspective = false;
  const double distance = 700.0;
  const SkyView view = make_view(CameraModel::kEquirect, 16, 8, 500.0, 20.0);
  Result<Image> image =
      composite_distance_scene(renderer.value(), view, distance, kSceneColour, options);
  ASSERT_TRUE(image.ok()) << image.message();
  const double f = std::exp(-params.fog->density_per_m * distance);
  for (const glm::vec4& p : image->pixels) {
    for (int c = 0; c < 3; ++c) {
      const double expected = f * kSceneColour[c] + (1.0 - f) * params.fog->colour[c];
      EXPECT_NEAR(p[c], expected, 1e-6 * expected);
    }
  }
}

}  // namespace
}  // namespace atmosphere
