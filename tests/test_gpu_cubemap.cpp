// The GPU cubemap (OSMesa) against the double-precision reference's (48
// wavelengths, 256 view / 128 shadow samples), single scattering on both sides,
// at 64x48 (faces of 16 pixels) over a few views: the same targets as the
// spectral mode's in test_gpu_vs_reference.cpp (mean relative luminance error
// <= 1%, p99 <= 3%, p99 CIEDE2000 <= 1), and the cross's empty cells empty on
// both sides. The camera's directions themselves are compared pixel by pixel in
// test_gpu_context.cpp (CameraMappingMatchesViewDirection).
#include <gtest/gtest.h>

#include <cstdio>

#include "atmosphere/image_compare.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/renderer.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::make_view;
using testing::render_view;
using testing::shared_context;

TEST(GpuCubemap, MatchesTheReferenceCubemap) {
  const AtmosphereParams params = earth_preset();
  const ReferenceIntegrator reference(params);
  Result<SkyRenderer> renderer = SkyRenderer::create(shared_context().loader());
  ASSERT_TRUE(renderer.ok()) << renderer.message();
  ASSERT_TRUE(renderer.value().set_colour(ColourSettings::spectral()).ok());
  std::printf("%7s %5s %5s | %6s %6s %6s %6s\n", "alt_km", "sun", "az", "mean%", "p99%", "dE",
              "p99dE");
  struct Case {
    double altitude_m, elevation_deg, azimuth_deg;
  };
  for (const Case& c : {Case{0.0, 10.0, 30.0}, Case{1000.0, 2.0, 120.0}, Case{10000.0, 60.0, -45.0},
                        Case{100000.0, 30.0, 200.0}}) {
    const SkyView view =
        make_view(CameraModel::kCubemap, 64, 48, c.altitude_m, c.elevation_deg, c.azimuth_deg);
    const Image ref = reference.render(view);
    Result<Image> gpu = render_view(renderer.value(), view, testing::single_scattering_draw());
    ASSERT_TRUE(gpu.ok()) << gpu.message();
    const ImageDifference d = compare_images(*gpu, ref);
    std::printf("%7.1f %5.1f %5.0f | %6.3f %6.3f %6.3f %6.3f\n", c.altitude_m / 1e3,
                c.elevation_deg, c.azimuth_deg, 100 * d.mean_relative_luminance_error,
                100 * d.p99_relative_luminance_error, d.mean_delta_e2000, d.p99_delta_e2000);
    EXPECT_EQ(d.alpha_mismatches, 0);
    EXPECT_LE(d.mean_relative_luminance_error, 0.01);
    EXPECT_LE(d.p99_relative_luminance_error, 0.03);
    EXPECT_LE(d.p99_delta_e2000, 1.0);
    // The empty cells: 6 of 12, transparent black on the GPU too.
    int empty = 0;
    for (const glm::vec4& p : gpu->pixels) empty += p.a == 0.0f ? 1 : 0;
    EXPECT_EQ(empty, 6 * 16 * 16);
  }
}

}  // namespace
}  // namespace atmosphere
