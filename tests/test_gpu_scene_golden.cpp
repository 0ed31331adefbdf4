// Golden snapshots of the demo scene (atmosphere-render render --scene demo) on
// the GPU backend: the engine-style frame of the tool (its geometry pass into a
// reversed-Z float depth buffer, the renderer's sky at the far plane, then its
// composite of aerial perspective and fog over the geometry), rendered by the
// tool itself as a user runs it, and compared with tests/golden/<name>.pfm and
// .png with support/golden.h's llvmpipe tolerance; on failure the actual and diff
// images are written to $ATMOSPHERE_TEST_OUTPUT_DIR/golden/.
//
// One view per fog mode (the presets in presets/fog/), the aerial perspective
// alone, and a hazy sunset. Regenerate them with tests/regenerate_goldens.sh.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "support/golden.h"
#include "support/gpu_support.h"
#include "support/run_command.h"

namespace {

using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kExe = ATMOSPHERE_RENDER_EXE;
const std::string kSource = ATMOSPHERE_SOURCE_DIR;

struct SceneGolden {
  const char* name;
  std::string args;  // after `render --scene demo --size 96x64`
  double exposure;   // cd^-1 m^2, for the PNG
};

// The sun behind the camera's left shoulder lights the faces the camera sees.
const std::string kSideLit = " --sun-elevation 20 --sun-azimuth 135";
std::string fog(const char* file) {
  return " --fog-params " + shell_quote(kSource + "/presets/fog/" + file);
}

std::vector<SceneGolden> goldens() {
  return {
      {"demo_aerial_sun20", kSideLit, 4e-4},
      {"demo_fog_linear", kSideLit + fog("linear.json"), 4e-4},
      {"demo_fog_exp", kSideLit + fog("exp.json"), 4e-4},
      {"demo_fog_exp2", kSideLit + fog("exp2.json"), 4e-4},
      {"demo_fog_height", kSideLit + fog("height-fog.json"), 4e-4},
      {"demo_sunset_hazy", " --preset earth-hazy --sun-elevation 2 --sun-azimuth 20", 1e-3},
  };
}

// For gtest's messages.
void PrintTo(const SceneGolden& g, std::ostream* os) { *os << g.name; }

class GpuSceneGolden : public ::testing::TestWithParam<SceneGolden> {};

TEST_P(GpuSceneGolden, MatchesTheStoredSnapshot) {
  if (kExe.empty()) GTEST_SKIP() << "atmosphere-render is not built";
  const SceneGolden& g = GetParam();
  const std::string dir =
      atmosphere::testing::test_output_dir(ATMOSPHERE_TEST_OUTPUT_DIR) + "/scene_golden";
  const std::string pfm = dir + "/" + g.name + ".pfm";
  const CommandResult r = atmosphere_test::run_command(
      shell_quote(kExe) + " render --backend gpu --scene demo --size 96x64" + g.args + " -o " +
          shell_quote(pfm),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("reversed-Z"), std::string::npos)
      << "llvmpipe has glClipControl, so the tool uses reversed Z: " << r.out;
  atmosphere::Result<atmosphere::Image> actual = atmosphere::read_pfm(pfm);
  ASSERT_TRUE(actual.ok()) << actual.message();
  // Each pixel centre is covered by one triangle or another; under another LLVM
  // a centre within ~1e-4 pixel of an edge may fall on the other side, so a few
  // pixels may change entirely.
  atmosphere::testing::GoldenTolerance tolerance;
  tolerance.hard_limit_pixels = actual->width * actual->height / 1000;
  atmosphere::testing::expect_matches_golden(
      kSource + "/tests/golden", atmosphere::testing::test_output_dir(ATMOSPHERE_TEST_OUTPUT_DIR),
      g.name, *actual, g.exposure, tolerance);
}

INSTANTIATE_TEST_SUITE_P(DemoScene, GpuSceneGolden, ::testing::ValuesIn(goldens()),
                         [](const ::testing::TestParamInfo<SceneGolden>& p) {
                           return std::string(p.param.name);
                         });

}  // namespace
