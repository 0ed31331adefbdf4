// Golden snapshots of a handful of canonical views, rendered on OSMesa and
// compared with tests/golden/<name>.pfm (linear sRGB, cd m^-2) and <name>.png
// (tone-mapped sRGB8, exposure chosen per view), with support/golden.h's
// tolerance for llvmpipe; on failure the actual and diff images are written to
// $ATMOSPHERE_TEST_OUTPUT_DIR/golden/.
//
// Regenerate the goldens (after an intended change; review the PNGs):
//   tests/regenerate_goldens.sh
// which runs this test with ATMOSPHERE_REGENERATE_GOLDENS=1.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/golden.h"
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
  testing::expect_matches_golden(golden_dir(), testing::test_output_dir(ATMOSPHERE_TEST_OUTPUT_DIR),
                                 g.name, *actual, g.exposure);
}

INSTANTIATE_TEST_SUITE_P(Canonical, GpuGolden, ::testing::ValuesIn(goldens()),
                         [](const ::testing::TestParamInfo<Golden>& p) {
                           return std::string(p.param.name);
                         });

}  // namespace
}  // namespace atmosphere
