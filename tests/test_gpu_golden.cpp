// Golden snapshots of a handful of canonical views, rendered on OSMesa and
// compared with tests/golden/<name>.pfm (linear sRGB, cd m^-2) and <name>.png
// (tone-mapped sRGB8, exposure chosen per view).
//
// Tolerance, suited to llvmpipe: the renders are deterministic for a given Mesa /
// LLVM / CPU, but another LLVM or CPU may contract multiply-adds differently or use
// other approximations of exp and pow (the CPU-vs-GPU function test measures such
// differences at ~1e-6 relative, up to ~1e-3 near the planet's shadow). A pixel
// therefore passes if each channel is within 1e-3 relative (plus 1e-3 cd m^-2)
// of the golden; at most 0.5% of the pixels (a sun-disk edge, a shadow terminator)
// may exceed that, up to 5e-2. The PNG must match to 1/255 per channel.
//
// On failure the actual image (<name>.actual.pfm/.png) and a diff image
// (<name>.diff.png: white where a pixel fails, grey ramp of the relative error
// elsewhere) are written to $ATMOSPHERE_TEST_OUTPUT_DIR/golden/.
//
// Regenerate the goldens (after an intended change; review the PNGs):
//   tests/regenerate_goldens.sh
// which runs this test with ATMOSPHERE_REGENERATE_GOLDENS=1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

using testing::make_view;
using testing::render_view;
using testing::shared_context;

struct Golden {
  const char* name;
  SkyView view;
  double exposure;
};

std::vector<Golden> goldens() {
  std::vector<Golden> g;
  g.push_back(
      {"fisheye_ground_sun30", make_view(CameraModel::kFisheye, 64, 64, 1.0, 30.0, 0.0), 1e-4});
  g.push_back(
      {"fisheye_ground_sun2", make_view(CameraModel::kFisheye, 64, 64, 1.0, 2.0, 90.0), 5e-4});
  g.push_back(
      {"equirect_10km_sun10", make_view(CameraModel::kEquirect, 96, 48, 10e3, 10.0, 45.0), 1e-4});
  SkyView space = make_view(CameraModel::kPerspective, 96, 64, 100e3, 20.0, 180.0);
  space.camera.fov_rad = radians(60.0);
  space.camera.pitch_rad = radians(-12.0);
  g.push_back({"perspective_100km_limb", space, 1e-4});
  SkyView hazy = make_view(CameraModel::kPerspective, 96, 64, 500.0, 5.0, 0.0);
  hazy.camera.fov_rad = radians(90.0);
  hazy.camera.pitch_rad = radians(10.0);
  g.push_back({"perspective_sunset_rgb", hazy, 3e-4});
  return g;
}

// For gtest's messages.
void PrintTo(const Golden& g, std::ostream* os) { *os << g.name; }

bool regenerate() {
  const char* env = std::getenv("ATMOSPHERE_REGENERATE_GOLDENS");
  return env != nullptr && std::string(env) == "1";
}

std::string golden_dir() { return std::string(ATMOSPHERE_SOURCE_DIR) + "/tests/golden"; }

Result<Image> render_golden(const Golden& g) {
  Result<SkyRenderer> renderer = SkyRenderer::create(shared_context().loader());
  if (!renderer) return Error{renderer.message()};
  const bool rgb = std::string(g.name).find("rgb") != std::string::npos;
  if (Status s =
          renderer.value().set_colour(rgb ? ColourSettings::rgb() : ColourSettings::spectral());
      !s) {
    return Error{s.message()};
  }
  return render_view(renderer.value(), g.view);
}

class GpuGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(GpuGolden, MatchesTheStoredSnapshot) {
  const Golden& g = GetParam();
  Result<Image> actual = render_golden(g);
  ASSERT_TRUE(actual.ok()) << actual.message();
  const std::string base = golden_dir() + "/" + g.name;
  if (regenerate()) {
    ASSERT_TRUE(write_pfm(base + ".pfm", *actual).ok());
    ASSERT_TRUE(write_png(base + ".png", *actual, g.exposure).ok());
    std::printf("regenerated %s.{pfm,png}\n", base.c_str());
    return;
  }
  Result<Image> expected = read_pfm(base + ".pfm");
  ASSERT_TRUE(expected.ok()) << expected.message()
                             << "\n(run tests/regenerate_goldens.sh to create the goldens)";
  Result<Srgb8Image> expected_png = read_png(base + ".png", 4);
  ASSERT_TRUE(expected_png.ok()) << expected_png.message();
  ASSERT_EQ(expected->width, actual->width);
  ASSERT_EQ(expected->height, actual->height);

  // PFM has no alpha: compare colour only, treating alpha-0 pixels as black.
  Image diff(actual->width, actual->height);
  int failing = 0;
  int over_hard_limit = 0;
  double worst = 0.0;
  for (int y = 0; y < actual->height; ++y) {
    for (int x = 0; x < actual->width; ++x) {
      const glm::vec4 a = actual->at(x, y).w > 0.0f ? actual->at(x, y) : glm::vec4(0.0f);
      const glm::vec4 e = expected->at(x, y);
      double pixel = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double tolerance = 1e-3 * std::abs(e[c]) + 1e-3;
        pixel = std::max(pixel, std::abs(a[c] - e[c]) / tolerance);
      }
      // pixel is in units of the tolerance: 50 = 5e-2 relative.
      worst = std::max(worst, pixel / 1e3);
      if (pixel > 1.0) ++failing;
      if (pixel > 50.0) ++over_hard_limit;
      const float shade = pixel > 1.0 ? 1.0f : static_cast<float>(0.5 * pixel);
      diff.at(x, y) = glm::vec4(shade, shade, shade, 1.0f);
    }
  }
  const int pixels = actual->width * actual->height;
  const Srgb8Image actual_png = encode_srgb8(*actual, g.exposure, 4);
  int png_off = 0;
  for (size_t i = 0; i < actual_png.pixels.size(); ++i) {
    if (std::abs(int(actual_png.pixels[i]) - int(expected_png->pixels[i])) > 1) ++png_off;
  }
  const bool ok = failing <= pixels / 200 && over_hard_limit == 0 && png_off == 0;
  EXPECT_LE(failing, pixels / 200) << g.name << ": pixels beyond 1e-3 relative";
  EXPECT_EQ(over_hard_limit, 0) << g.name << ": pixels beyond 5e-2 relative";
  EXPECT_EQ(png_off, 0) << g.name << ": PNG channels more than 1/255 off";
  std::printf("%-24s %d/%d pixels beyond 1e-3 (worst %.2e relative), PNG channels off: %d\n",
              g.name, failing, pixels, worst, png_off);
  if (!ok) {
    const std::string dir = testing::test_output_dir(ATMOSPHERE_TEST_OUTPUT_DIR) + "/golden";
    std::system(("mkdir -p '" + dir + "'").c_str());
    const std::string out = dir + "/" + g.name;
    EXPECT_TRUE(write_pfm(out + ".actual.pfm", *actual).ok());
    EXPECT_TRUE(write_png(out + ".actual.png", *actual, g.exposure).ok());
    Srgb8Image diff8(diff.width, diff.height, 3);
    for (int y = 0; y < diff.height; ++y) {
      for (int x = 0; x < diff.width; ++x) {
        const auto v = static_cast<std::uint8_t>(std::lround(255.0f * diff.at(x, y).x));
        std::uint8_t* p = diff8.at(x, y);
        p[0] = p[1] = p[2] = v;
      }
    }
    EXPECT_TRUE(write_png(out + ".diff.png", diff8).ok());
    ADD_FAILURE() << "wrote " << out << ".actual.pfm, .actual.png and .diff.png";
  }
}

INSTANTIATE_TEST_SUITE_P(Canonical, GpuGolden, ::testing::ValuesIn(goldens()),
                         [](const ::testing::TestParamInfo<Golden>& p) {
                           return std::string(p.param.name);
                         });

}  // namespace
}  // namespace atmosphere
