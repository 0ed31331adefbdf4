// The GPU sky (OSMesa) against the double-precision reference integrator
// (48 wavelengths, 256 view / 128 shadow samples), single scattering on both
// sides (test_gpu_multiple_scattering.cpp has the rest), over the view suite:
// sun elevation -4, 2, 10, 30, 60, 90 degrees; camera at 0 m, 1 km, 10 km, the top
// of the atmosphere (60 km) and 100 km; fisheye (48x48) and equirect (64x32).
// Mean and p99 relative luminance error and CIEDE2000 (tone-mapped so that the
// reference's mean luminance maps to 1/2) are printed as a table and bounded.
// The same comparison at any size: build/demo/atmosphere-compare.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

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

struct Row {
  SkyView view;
  ImageDifference spectral;
  ImageDifference rgb;
};

// Renders the whole suite once (the reference renders are the expensive part) and
// keeps the rows for the tests below.
const std::vector<Row>& suite() {
  static const std::vector<Row> rows = [] {
    std::vector<Row> out;
    const AtmosphereParams params = earth_preset();
    const ReferenceIntegrator reference(params);
    Result<SkyRenderer> spectral = SkyRenderer::create(shared_context().loader());
    Result<SkyRenderer> rgb = SkyRenderer::create(shared_context().loader());
    if (!spectral || !rgb) {
      ADD_FAILURE() << spectral.message() << rgb.message();
      return out;
    }
    EXPECT_TRUE(spectral.value().set_colour(ColourSettings::spectral()).ok());
    EXPECT_TRUE(rgb.value().set_colour(ColourSettings::rgb()).ok());
    const double top = params.top_radius_m - params.bottom_radius_m;
    std::printf("%-9s %7s %5s | %-29s | %-29s\n", "", "", "", "spectral (24 wavelengths)",
                "rgb (3 wavelengths)");
    std::printf("%-9s %7s %5s | %6s %6s %6s %6s | %6s %6s %6s %6s\n", "camera", "alt_km", "sun",
                "mean%", "p99%", "dE", "p99dE", "mean%", "p99%", "dE", "p99dE");
    for (CameraModel model : {CameraModel::kFisheye, CameraModel::kEquirect}) {
      for (double altitude : {0.0, 1000.0, 10000.0, top, 100000.0}) {
        for (double elevation : {-4.0, 2.0, 10.0, 30.0, 60.0, 90.0}) {
          Row row;
          row.view = model == CameraModel::kFisheye
                         ? make_view(model, 48, 48, altitude, elevation, 30.0)
                         : make_view(model, 64, 32, altitude, elevation, 30.0);
          const Image ref = reference.render(row.view);
          Result<Image> a =
              render_view(spectral.value(), row.view, testing::single_scattering_draw());
          Result<Image> b = render_view(rgb.value(), row.view, testing::single_scattering_draw());
          if (!a || !b) {
            ADD_FAILURE() << a.message() << b.message();
            return out;
          }
          row.spectral = compare_images(*a, ref);
          row.rgb = compare_images(*b, ref);
          std::printf("%-9s %7.1f %5.1f | %6.3f %6.3f %6.3f %6.3f | %6.2f %6.2f %6.3f %6.3f\n",
                      model == CameraModel::kFisheye ? "fisheye" : "equirect", altitude / 1e3,
                      elevation, 100 * row.spectral.mean_relative_luminance_error,
                      100 * row.spectral.p99_relative_luminance_error,
                      row.spectral.mean_delta_e2000, row.spectral.p99_delta_e2000,
                      100 * row.rgb.mean_relative_luminance_error,
                      100 * row.rgb.p99_relative_luminance_error, row.rgb.mean_delta_e2000,
                      row.rgb.p99_delta_e2000);
          out.push_back(row);
        }
      }
    }
    std::fflush(stdout);
    return out;
  }();
  return rows;
}

std::string describe(const SkyView& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%s at %.0f m, sun %.0f deg",
                v.camera.model == CameraModel::kFisheye ? "fisheye" : "equirect", v.altitude_m,
                v.sun_elevation_rad * 180.0 / 3.14159265358979);
  return text;
}

TEST(GpuVsReference, SuiteCoversEveryView) {
  EXPECT_EQ(suite().size(), 2u * 5u * 6u);
  for (const Row& row : suite()) {
    EXPECT_EQ(row.spectral.alpha_mismatches, 0) << describe(row.view);
    EXPECT_EQ(row.rgb.alpha_mismatches, 0) << describe(row.view);
  }
}

// The targets for the spectral mode, per view.
TEST(GpuVsReference, SpectralModeMeetsTheTargets) {
  double worst_mean = 0.0;
  double worst_p99 = 0.0;
  double worst_de = 0.0;
  for (const Row& row : suite()) {
    EXPECT_LE(row.spectral.mean_relative_luminance_error, 0.01) << describe(row.view);
    EXPECT_LE(row.spectral.p99_relative_luminance_error, 0.03) << describe(row.view);
    // Below 1 is a difference an observer cannot see side by side.
    EXPECT_LE(row.spectral.p99_delta_e2000, 1.0) << describe(row.view);
    worst_mean = std::max(worst_mean, row.spectral.mean_relative_luminance_error);
    worst_p99 = std::max(worst_p99, row.spectral.p99_relative_luminance_error);
    worst_de = std::max(worst_de, row.spectral.p99_delta_e2000);
  }
  std::printf("spectral worst: mean %.3f%%, p99 %.3f%%, p99 dE00 %.3f\n", 100 * worst_mean,
              100 * worst_p99, worst_de);
}

// The RGB fast path: 3 wavelengths converted to XYZ by weights fitted to the
// atmosphere's spectra (rgb_weights.h). Its error is dominated by that conversion (the
// same views with 48 GPU wavelengths stay within the spectral bounds), which is
// deterministic, so its bounds are regression bounds, not derived ones: the
// worst values measured at these sizes (llvmpipe, Mesa 22.3.6) times
// kRegressionMargin = 1.25: the margin covers quadrature and float
// differences of another GL implementation, which move the spectral mode's errors
// by well under a quarter of the RGB values (the spectral mean is below 0.4%).
// Measured worst, sun at -4 or 2 deg (ozone's Chappuis band shapes the twilight
// spectrum between the three samples): mean 2.82%, p99 28.1%, mean dE00 7.61,
// p99 dE00 10.6 (2.58% and 24.6% before the march was split at the planet's
// shadow: its errors there, +18% and more at single wavelengths, had offset part
// of the conversion's; tests/test_twilight.cpp); sun at 10 deg and up: mean
// 0.85%, p99 1.65%, p99 dE00 4.70 (with spectrum_to_xyz_weights' hat
// reconstruction before: 13.3%, 98.6%, 11.0, 14.0; 4.4%, 7.7%, 5.6).
constexpr double kRegressionMargin = 1.25;
TEST(GpuVsReference, RgbModeStaysWithinItsRegressionBounds) {
  double worst[2][4] = {};
  for (const Row& row : suite()) {
    const ImageDifference& d = row.rgb;
    const bool day = row.view.sun_elevation_rad >= 10.0 * 3.14159265358979 / 180.0 - 1e-9;
    double* w = worst[day ? 1 : 0];
    w[0] = std::max(w[0], d.mean_relative_luminance_error);
    w[1] = std::max(w[1], d.p99_relative_luminance_error);
    w[2] = std::max(w[2], d.mean_delta_e2000);
    w[3] = std::max(w[3], d.p99_delta_e2000);
    EXPECT_LE(d.mean_relative_luminance_error, kRegressionMargin * 0.0282) << describe(row.view);
    EXPECT_LE(d.p99_relative_luminance_error, kRegressionMargin * 0.281) << describe(row.view);
    EXPECT_LE(d.mean_delta_e2000, kRegressionMargin * 7.61) << describe(row.view);
    EXPECT_LE(d.p99_delta_e2000, kRegressionMargin * 10.6) << describe(row.view);
    if (day) {
      EXPECT_LE(d.mean_relative_luminance_error, kRegressionMargin * 0.0085) << describe(row.view);
      EXPECT_LE(d.p99_relative_luminance_error, kRegressionMargin * 0.0165) << describe(row.view);
      EXPECT_LE(d.p99_delta_e2000, kRegressionMargin * 4.70) << describe(row.view);
    }
  }
  std::printf("rgb worst, sun below 10 deg: mean %.2f%%, p99 %.2f%%, dE00 %.2f, p99 dE00 %.2f\n",
              100 * worst[0][0], 100 * worst[0][1], worst[0][2], worst[0][3]);
  std::printf("rgb worst, sun 10 deg and up: mean %.2f%%, p99 %.2f%%, dE00 %.2f, p99 dE00 %.2f\n",
              100 * worst[1][0], 100 * worst[1][1], worst[1][2], worst[1][3]);
}

}  // namespace
}  // namespace atmosphere
