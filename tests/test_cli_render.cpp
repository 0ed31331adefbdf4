// `atmosphere-render render`, run as a user runs it: small renders give valid PNG
// and PFM files that agree with each other, bad input exits with 2 and a message
// naming what is wrong, failures at run time exit with 1, and no failure leaves an
// output file (or a temporary one) behind. Scenes (--scene demo,
// --scene-distance) render on both backends, agree between them, and put the
// demo's geometry where its ray caster (demo_scene.h) sees it; --fog-params
// replaces the parameters' fog.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <glm/geometric.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/image_compare.h"
#include "atmosphere/image_io.h"
#include "atmosphere/params.h"
#include "atmosphere/quality_presets.h"
#include "atmosphere/units.h"
#include "demo_scene.h"
#include "support/cli_test.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kExe = ATMOSPHERE_RENDER_EXE;
const std::string& kFast = atmosphere_test::kFastReferenceFlags;

class CliRender : public atmosphere_test::CliTest {
 protected:
  CliRender() : CliTest(kExe, "cli_render", "atmosphere-render is not built") {}
  CommandResult render(const std::string& args) { return run_tool("render " + args); }

  // Renders `args` to name.pfm and reads it back.
  atmosphere::Image render_pfm(const std::string& args, const std::string& name,
                               std::string* summary = nullptr) {
    const CommandResult r = render(args + " -o " + shell_quote(out(name + ".pfm")));
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    if (summary != nullptr) *summary = r.out;
    auto image = atmosphere::read_pfm(out(name + ".pfm"));
    EXPECT_TRUE(image.ok()) << image.message();
    return image.ok() ? *image : atmosphere::Image();
  }
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string kFogDir = std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/fog/";

TEST_F(CliRender, SmallEquirectGivesMatchingPngAndPfm) {
  const std::string view = "--camera equirect --size 32x16 --sun-elevation 20" + kFast;
  const CommandResult png = render(view + " -o " + shell_quote(out("sky.png")));
  ASSERT_EQ(png.exit_code, 0) << png.err;
  EXPECT_NE(png.out.find("32x16"), std::string::npos) << png.out;
  EXPECT_NE(png.out.find("reference"), std::string::npos) << png.out;
  EXPECT_NE(png.out.find("samples/s"), std::string::npos) << png.out;
  EXPECT_EQ(std::count(png.out.begin(), png.out.end(), '\n'), 1) << png.out;
  EXPECT_TRUE(png.err.empty()) << "stderr is not a terminal, so no progress bar: " << png.err;

  const CommandResult pfm = render(view + " -o " + shell_quote(out("sky.pfm")));
  ASSERT_EQ(pfm.exit_code, 0) << pfm.err;

  const auto image = atmosphere::read_png(out("sky.png"));
  ASSERT_TRUE(image.ok()) << image.message();
  EXPECT_EQ(image->width, 32);
  EXPECT_EQ(image->height, 16);
  EXPECT_EQ(image->channels, 3);  // equirect: a ray through every pixel

  const auto linear = atmosphere::read_pfm(out("sky.pfm"));
  ASSERT_TRUE(linear.ok()) << linear.message();
  ASSERT_EQ(linear->width, 32);
  ASSERT_EQ(linear->height, 16);
  for (const glm::vec4& p : linear->pixels) {
    ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
  }
  // The sky above the horizon is lit and blue-ish away from the sun.
  const glm::vec4 up = linear->at(16, 2);
  EXPECT_GT(up.g, 0.0f);
  EXPECT_GT(up.b, up.r);
  // The reference is deterministic, so the PNG is the PFM's values encoded.
  EXPECT_EQ(image->pixels,
            atmosphere::encode_srgb8(*linear, atmosphere::kDefaultExposure, 3).pixels);
  EXPECT_EQ(entries(), (std::vector<std::string>{"sky.pfm", "sky.png"}));
}

TEST_F(CliRender, GpuIsTheDefaultBackendAndAgreesWithItsOwnPfm) {
  const std::string view = "--camera equirect --size 32x16 --sun-elevation 20 --wavelengths 8";
  const CommandResult png = render(view + " -o " + shell_quote(out("sky.png")));
  ASSERT_EQ(png.exit_code, 0) << png.err;
  EXPECT_NE(png.out.find("backend gpu"), std::string::npos) << png.out;
  const CommandResult pfm = render(view + " -o " + shell_quote(out("sky.pfm")));
  ASSERT_EQ(pfm.exit_code, 0) << pfm.err;
  const auto image = atmosphere::read_png(out("sky.png"));
  const auto linear = atmosphere::read_pfm(out("sky.pfm"));
  ASSERT_TRUE(image.ok() && linear.ok());
  EXPECT_EQ(image->pixels,
            atmosphere::encode_srgb8(*linear, atmosphere::kDefaultExposure, 3).pixels);
}

TEST_F(CliRender, FisheyePngIsTransparentOutsideTheCircle) {
  const CommandResult r =
      render("--size 16x16 --exposure 2e-4" + kFast + " -o " + shell_quote(out("fisheye.png")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto image = atmosphere::read_png(out("fisheye.png"));
  ASSERT_TRUE(image.ok()) << image.message();
  ASSERT_EQ(image->channels, 4);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(image->at(0, 0)[c], 0);
  EXPECT_EQ(image->at(8, 8)[3], 255);
  EXPECT_GT(image->at(8, 8)[2], 0);
}

TEST_F(CliRender, PerspectiveWithAParamsFile) {
  {
    std::ofstream file(out("air.json"));
    file << R"({"bottom_radius_m": 6360000, "top_radius_m": 6420000,
      "rayleigh": {"scattering_per_m": {"at_nm": 550, "value": 1.3558e-5, "angstrom_exponent": 4},
                   "density": {"type": "exponential", "scale_height_m": 8000}}})";
  }
  const CommandResult r = render("--params " + shell_quote(out("air.json")) +
                                 " --camera perspective --size 12x8 --fov 60 --yaw 30 --pitch 10" +
                                 kFast + " -o " + shell_quote(out("p.pfm")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto image = atmosphere::read_pfm(out("p.pfm"));
  ASSERT_TRUE(image.ok()) << image.message();
  EXPECT_EQ(image->width, 12);
  EXPECT_EQ(image->height, 8);
}

struct BadInput {
  std::string args;
  std::string message;  // a part of the error message
};

TEST_F(CliRender, UsageErrorsExitWith2AndWriteNothing) {
  {
    std::ofstream file(out("typo.json"));
    file << R"({"bottom_radius_m": 6360000, "top_radius_m": 6420000,
      "rayleigh": {"scattering_per_m": 1e-5,
                   "density": {"type": "exponential", "scale_heigth_m": 8000}}})";
  }
  {
    std::ofstream file(out("broken.json"));
    file << "{\"bottom_radius_m\": 6360000,\n \"top_radius_m\": }";
  }
  const std::string o = " -o " + shell_quote(out("sky.png"));
  const std::vector<BadInput> cases = {
      {"--no-such-flag" + o, "--no-such-flag"},
      {"--size 0x5" + o, "--size"},
      {"--size abc" + o, "--size"},
      {"--size 16x" + o, "--size"},
      {"--size -4x4" + o, "--size"},
      {"--size 4x4x4" + o, "--size"},
      {"--preset mars" + o, "earth-hazy"},
      {"--camera orbit" + o, "equirect"},
      {"--backend warp" + o, "reference"},
      {"--wavelengths many" + o, "--wavelengths"},
      // The valid range is the backend's, stated the same way on both sides of it.
      {"--backend reference --wavelengths 0" + o,
       "--wavelengths: 0 is out of range; valid: 1..1000"},
      {"--backend reference --wavelengths 1001" + o,
       "--wavelengths: 1001 is out of range; valid: 1..1000"},
      {"--backend gpu --wavelengths 0" + o, "--wavelengths: 0 is out of range; valid: 1..64"},
      {"--backend gpu --wavelengths 65" + o, "--wavelengths: 65 is out of range; valid: 1..64"},
      {"--sun-elevation 91" + o, "--sun-elevation"},
      {"--sun-elevation nan" + o, "--sun-elevation"},
      {"--fov 0 --camera perspective" + o, "--fov"},
      {"--altitude -1" + o, "--altitude"},
      // The rejected value with the digits that tell it from the limit.
      {"--altitude 1.0000001e9" + o,
       "--altitude: 1.0000001e+09 is out of range; valid: [0, 1e+09] m"},
      {"--exposure 0" + o, "--exposure"},
      {"--backend reference --view-samples 0" + o, "--view-samples"},
      {"--preset earth --params x.json" + o, "--params"},
      {"--params " + shell_quote(out("typo.json")) + o, "scale_heigth_m"},
      {"--params " + shell_quote(out("broken.json")) + o, "line"},
      {"--params " + shell_quote(out("missing.json")) + o, "missing.json"},
      {"-o " + shell_quote(out("sky.jpg")), ".pfm"},
      {"-o " + shell_quote(out("sky")), ".png"},
      {"--backend reference --scattering-orders 0" + o, "--scattering-orders"},
      {"--backend reference --scattering-orders many" + o, "--scattering-orders"},
      {"--backend reference --samples 8" + o, "--samples"},
      {"--backend reference --seed 8" + o, "--seed"},
      {"--backend reference --scattering-orders all --samples -3" + o, "--samples"},
      {"--backend reference --scattering-orders all --samples 1" + o, "--samples"},
      {"--backend reference --scattering-orders all --scene-distance 100" + o,
       "--scattering-orders"},
  };
  for (const BadInput& c : cases) {
    const CommandResult r = render(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
  EXPECT_EQ(entries(), (std::vector<std::string>{"broken.json", "typo.json"}));
}

TEST_F(CliRender, PathTracedReferenceIsDeterministicAndFinite) {
  const std::string view =
      "--backend reference --scattering-orders all --samples 4 --seed 2 --camera equirect "
      "--size 8x4 --wavelengths 4 --view-samples 32 --shadow-samples 16";
  std::string summary;
  const atmosphere::Image a = render_pfm(view, "a", &summary);
  EXPECT_NE(summary.find("path traced, orders all, 4 samples, seed 2"), std::string::npos)
      << summary;
  const atmosphere::Image b = render_pfm(view + " --threads 1", "b");
  ASSERT_EQ(a.pixels.size(), 32u);
  EXPECT_EQ(a.pixels, b.pixels);
  for (const glm::vec4& p : a.pixels) {
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(p[c]));
    EXPECT_GT(p.g, 0.0f);
  }
  const atmosphere::Image other = render_pfm(
      "--backend reference --scattering-orders all --samples 4 --seed 3 --camera "
      "equirect --size 8x4 --wavelengths 4 --view-samples 32 --shadow-samples 16",
      "c");
  EXPECT_NE(other.pixels, a.pixels);
}

TEST_F(CliRender, UnwritableOutputExitsWith1AndLeavesNothing) {
  const std::string view = "--camera equirect --size 8x4" + kFast;
  const CommandResult missing = render(view + " -o " + shell_quote(out("no/such/sky.png")));
  EXPECT_EQ(missing.exit_code, 1) << missing.err;
  EXPECT_NE(missing.err.find("does not exist"), std::string::npos) << missing.err;

  // The destination is a directory: the image is rendered, the write fails.
  fs::create_directory(out("taken.png"));
  const CommandResult taken = render(view + " -o " + shell_quote(out("taken.png")));
  EXPECT_EQ(taken.exit_code, 1) << taken.err;
  EXPECT_NE(taken.err.find("taken.png"), std::string::npos) << taken.err;
  EXPECT_TRUE(fs::is_empty(out("taken.png")));
  EXPECT_EQ(entries(), std::vector<std::string>{"taken.png"});
}

TEST_F(CliRender, HelpExitsWith0) {
  const CommandResult r = render("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* flag :
       {"--preset", "--params", "--sun-elevation", "--sun-azimuth", "--altitude", "--camera",
        "--size", "--fov", "--yaw", "--pitch", "--exposure", "--backend", "--wavelengths", "-o",
        "--scene", "--scene-distance", "--scene-colour", "--fog-params"}) {
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  }
}

TEST_F(CliRender, SceneUsageErrorsExitWith2AndWriteNothing) {
  {
    std::ofstream file(out("typo-fog.json"));
    file << R"({"mode": "exp", "densty_per_m": 0.001, "colour": [1, 1, 1]})";
  }
  const std::string earth = std::string(ATMOSPHERE_SOURCE_DIR) + "/presets/earth.json";
  const std::string o = " -o " + shell_quote(out("sky.png"));
  const std::vector<BadInput> cases = {
      {"--scene forest" + o, "--scene: unknown scene 'forest'; valid: none, demo"},
      {"--scene demo --scene-distance 100" + o,
       "--scene-distance and --scene demo are mutually exclusive"},
      {"--scene none --scene-distance 100" + o, "--scene-distance M [--scene-colour R,G,B]"},
      {"--scene-distance 0" + o, "--scene-distance: 0 is out of range; valid: (0, "},
      {"--scene-distance -3" + o, "--scene-distance: -3 is out of range"},
      {"--scene-distance nan" + o, "--scene-distance: nan is out of range"},
      {"--scene-distance inf" + o, "--scene-distance: inf is out of range"},
      {"--scene-distance 2e9" + o, "--scene-distance: 2e+09 is out of range"},
      {"--scene-distance far" + o, "--scene-distance"},
      {"--scene-colour 1,2,3" + o, "--scene-colour needs --scene-distance"},
      {"--scene demo --scene-colour 1,2,3" + o, "--scene-colour needs --scene-distance"},
      {"--scene-distance 10 --scene-colour 1,2" + o, "--scene-colour: '1,2' has 2 values"},
      {"--scene-distance 10 --scene-colour 1,-2,3" + o, "--scene-colour: -2 is negative"},
      {"--scene-distance 10 --scene-colour red,0,0" + o, "--scene-colour: 'red'"},
      {"--scene demo --camera fisheye" + o, "--scene demo needs --camera perspective"},
      {"--scene demo --camera equirect" + o, "--scene demo needs --camera perspective"},
      {"--fog-params " + shell_quote(out("missing.json")) + o, "missing.json"},
      {"--fog-params " + shell_quote(out("typo-fog.json")) + o, "densty_per_m"},
      {"--fog-params " + shell_quote(earth) + o, "--fog-params: invalid fog file"},
  };
  for (const BadInput& c : cases) {
    const CommandResult r = render(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"typo-fog.json"});
}

TEST_F(CliRender, QualityUsageErrorsExitWith2AndWriteNothing) {
  const std::string o = " -o " + shell_quote(out("sky.png"));
  const std::vector<BadInput> cases = {
      {"--quality ultra" + o, "unknown quality preset 'ultra'; valid: fast, default, high"},
      {"--quality 'view=0'" + o, "view=an integer in [1, 1024]"},
      {"--quality 'sky=table96x63/16'" + o, "sky_view_height = 63 is odd"},
      {"--quality fast --error-budget mean=1%" + o, "mutually exclusive"},
      {"--quality fast --colour rgb" + o, "--colour cannot be combined"},
      {"--quality fast --wavelengths 8" + o, "--wavelengths cannot be combined"},
      {"--error-budget p99_de=2 --gpu-view-samples 8" + o, "--gpu-view-samples cannot be combined"},
      {"--quality fast --backend reference" + o, "the reference backend has none"},
      {"--error-budget ''" + o, "--error-budget: error budget: empty"},
      {"--error-budget avg=1%" + o, "unknown key 'avg'"},
      {"--error-budget mean=-1" + o, "must be a finite number > 0"},
      {"--error-budget p99_de=2%" + o, "not a percentage"},
      {"--error-budget mean=1e-12" + o, "no measured configuration meets the error budget"},
  };
  for (const BadInput& c : cases) {
    const CommandResult r = render(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
  EXPECT_TRUE(entries().empty());
}

// --quality and --error-budget reach the GPU renderer: the preset's colour mode
// shows in the summary, a configuration's text works as a preset does, and the
// budget names the configuration it chose.
TEST_F(CliRender, QualityPresetAndErrorBudgetRender) {
  const std::string view = " --camera equirect --size 32x16 --sun-elevation 20";
  std::string summary;
  const atmosphere::Image fast = render_pfm("--quality fast" + view, "fast", &summary);
  EXPECT_NE(summary.find("(rgb, 3 wavelengths"), std::string::npos) << summary;
  EXPECT_NE(summary.find(", quality fast,"), std::string::npos) << summary;
  const atmosphere::Image text = render_pfm(
      "--quality " +
          shell_quote(atmosphere::to_string(atmosphere::quality_preset("fast").value())) + view,
      "text");
  EXPECT_EQ(fast.pixels, text.pixels);
  render_pfm("--error-budget p99_de=1000" + view, "budget", &summary);
  EXPECT_NE(summary.find("quality for p99_de=1000: "), std::string::npos) << summary;
}

// The test scene on a fisheye (a camera without a projection matrix): the GPU's
// composite over a distance texture and the reference's Scene callback agree,
// and the scene covers every pixel with a ray, on both.
TEST_F(CliRender, DistanceSceneAgreesBetweenBackendsAndCoversTheSky) {
  const std::string view = "--camera fisheye --size 48x32 --sun-elevation 20 --sun-azimuth 40";
  const std::string scene = " --scene-distance 2000 --scene-colour 500,800,1200";
  std::string summary;
  const atmosphere::Image gpu = render_pfm(view + scene, "gpu", &summary);
  EXPECT_NE(summary.find("scene at 2000 m (colour 500,800,1200 cd m^-2)"), std::string::npos)
      << summary;
  const atmosphere::Image reference = render_pfm(view + scene + kFast, "reference");
  ASSERT_EQ(gpu.width, 48);
  ASSERT_EQ(reference.width, 48);
  const atmosphere::ImageDifference d = atmosphere::compare_images(gpu, reference);
  EXPECT_LT(d.mean_relative_luminance_error, 0.05);
  EXPECT_LT(d.max_relative_luminance_error, 0.2);
  std::printf("distance scene, GPU vs reference: mean %.2e, max %.2e relative luminance error\n",
              d.mean_relative_luminance_error, d.max_relative_luminance_error);

  // A point 1 m away is its own colour on every pixel with a ray: no sky shows.
  // (A PFM has no alpha: camera.h says which pixels have a ray.)
  atmosphere::Camera fisheye;
  fisheye.width = 48;
  fisheye.height = 32;
  const glm::vec3 colour(500.0f, 800.0f, 1200.0f);
  for (const std::string& backend : {std::string(), kFast}) {
    const atmosphere::Image near =
        render_pfm(view + " --scene-distance 1 --scene-colour 500,800,1200" + backend, "near");
    int rays = 0;
    for (int y = 0; y < near.height; ++y) {
      for (int x = 0; x < near.width; ++x) {
        const glm::vec3 p(near.at(x, y));
        if (!atmosphere::view_direction(fisheye, x + 0.5, y + 0.5)) {
          ASSERT_EQ(p, glm::vec3(0.0f)) << x << "," << y;
          continue;
        }
        ++rays;
        ASSERT_LT(glm::length(p - colour), 1e-2f * glm::length(colour))
            << (backend.empty() ? "gpu" : "reference") << " at " << x << "," << y;
      }
    }
    EXPECT_GT(rays, 48 * 32 / 2);
  }
}

// Luminance, cd m^-2.
double luminance(const glm::vec4& p) { return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b; }

TEST_F(CliRender, DemoSceneRendersOnBothBackendsAlike) {
  const std::string view = "--scene demo --size 48x32 --sun-elevation 25 --sun-azimuth 120";
  std::string summary;
  // No --camera: the demo's default is the perspective camera.
  // Single scattering on both, as the reference integrator computes it.
  const atmosphere::Image gpu = render_pfm(view + " --scattering-orders 1", "gpu", &summary);
  EXPECT_NE(summary.find("48x32 perspective, scene demo"), std::string::npos) << summary;
  const atmosphere::Image reference = render_pfm(view + kFast, "reference", &summary);
  EXPECT_NE(summary.find("scene demo"), std::string::npos) << summary;
  const atmosphere::ImageDifference d = atmosphere::compare_images(gpu, reference);
  EXPECT_LT(d.mean_relative_luminance_error, 0.05);
  std::printf("demo scene, GPU vs reference: mean %.2e, p99 %.2e relative luminance error\n",
              d.mean_relative_luminance_error, d.p99_relative_luminance_error);
}

// The GPU's rasterised demo scene differs from the sky alone exactly where the
// ray caster meets the scene through each pixel centre (pixels on an object's
// outline, whose neighbours disagree, are left out).
TEST_F(CliRender, DemoSceneGpuHasGeometryWhereTheRayCasterSeesIt) {
  const int w = 48, h = 32;
  // Single scattering: with the sky's light on it, the planet's ground beyond
  // the scene can come within 2 % of the demo's ground.
  const std::string view =
      "--camera perspective --size 48x32 --sun-elevation 10 --scattering-orders 1";
  const atmosphere::Image scene = render_pfm(view + " --scene demo", "scene");
  const atmosphere::Image sky = render_pfm(view, "sky");
  ASSERT_EQ(scene.width, w);
  ASSERT_EQ(sky.width, w);

  atmosphere::Camera camera;
  camera.model = atmosphere::CameraModel::kPerspective;
  camera.width = w;
  camera.height = h;
  camera.fov_rad = atmosphere::radians(90.0);
  atmosphere::SkyView sky_view;
  sky_view.sun_elevation_rad = atmosphere::radians(10.0);
  const atmosphere_render::DemoScene demo =
      atmosphere_render::make_demo_scene(atmosphere::sun_direction(sky_view));
  std::vector<int> hit(w * h);  // object + 1, 0 for the sky
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto d = atmosphere::view_direction(camera, x + 0.5, y + 0.5);
      const auto point = atmosphere_render::intersect(demo, glm::dvec3(0.0, 0.0, 1.0), *d);
      hit[y * w + x] = point ? point->object + 1 : 0;
    }
  }
  int geometry = 0, open_sky = 0;
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const int c = hit[y * w + x];
      if (hit[y * w + x - 1] != c || hit[y * w + x + 1] != c || hit[(y - 1) * w + x] != c ||
          hit[(y + 1) * w + x] != c) {
        continue;
      }
      const double a = luminance(scene.at(x, y)), b = luminance(sky.at(x, y));
      const double change = std::abs(a - b) / b;
      if (c > 0) {
        ++geometry;
        EXPECT_GT(change, 0.02) << demo.objects[c - 1].name << " at " << x << "," << y;
      } else {
        ++open_sky;
        EXPECT_LT(change, 0.01) << "sky at " << x << "," << y;
      }
    }
  }
  EXPECT_GT(geometry, w * h / 3);
  EXPECT_GT(open_sky, w * h / 4);
}

TEST_F(CliRender, FogParamsReplacesTheParametersFog) {
  const std::string air =
      R"("bottom_radius_m": 6360000, "top_radius_m": 6420000,
      "rayleigh": {"scattering_per_m": {"at_nm": 550, "value": 1.3558e-5, "angstrom_exponent": 4},
                   "density": {"type": "exponential", "scale_height_m": 8000}})";
  {
    std::ofstream file(out("exp-fog.json"));
    file << "{" << air
         << R"(, "fog": {"mode": "exp", "density_per_m": 0.002, "colour": [1, 1, 1]}})";
  }
  {
    std::ofstream file(out("linear-fog.json"));
    file << "{" << air << R"(, "fog": )" << read_text(kFogDir + "linear.json") << "}";
  }
  const std::string view =
      "--camera equirect --size 16x8 --scene-distance 500 --scene-colour 100,100,100" + kFast;
  std::string summary;
  const atmosphere::Image own =
      render_pfm(view + " --params " + shell_quote(out("exp-fog.json")), "own", &summary);
  EXPECT_NE(summary.find("fog exp"), std::string::npos) << summary;
  const atmosphere::Image replaced =
      render_pfm(view + " --params " + shell_quote(out("exp-fog.json")) + " --fog-params " +
                     shell_quote(kFogDir + "linear.json"),
                 "replaced", &summary);
  EXPECT_NE(summary.find("fog linear"), std::string::npos) << summary;
  const atmosphere::Image inline_fog =
      render_pfm(view + " --params " + shell_quote(out("linear-fog.json")), "inline");
  // The reference is deterministic: the fog file gives exactly the fog section's image.
  EXPECT_EQ(replaced.pixels, inline_fog.pixels);
  EXPECT_NE(replaced.pixels, own.pixels);

  // A GL fog on the sky alone has nothing to act on: a note says so.
  const CommandResult note =
      render("--camera equirect --size 16x8 --fog-params " + shell_quote(kFogDir + "exp.json") +
             kFast + " -o " + shell_quote(out("sky.png")));
  EXPECT_EQ(note.exit_code, 0) << note.err;
  EXPECT_NE(note.err.find("note: --fog-params"), std::string::npos) << note.err;
}

// Parameter files that passed validation and rendered NaN with exit 0 (issue 11):
// each is a usage error now, named in the message, and no image is written.
// Inside the envelope's edges at once (the densest media on the largest planet,
// g 0.99, the brightest and smallest sun), the GPU renders every pixel finite.
TEST_F(CliRender, NonFiniteParameterFilesExitWith2AndEnvelopeEdgesRenderFinite) {
  using atmosphere::AtmosphereParams;
  using atmosphere::SpectrumSpec;
  const auto write = [&](const std::string& name,
                         const std::function<void(AtmosphereParams&)>& edit) {
    AtmosphereParams p = atmosphere::earth_preset();
    edit(p);
    const std::string path = out(name + ".json");
    std::ofstream(path) << atmosphere::params_to_json(p);
    return path;
  };
  struct Case {
    std::string name;
    std::function<void(AtmosphereParams&)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"irradiance",
       [](AtmosphereParams& p) { p.solar_irradiance = SpectrumSpec::constant(1e308); },
       "solar_irradiance = 1e+308: out of range; valid range: [0, 1e6] W m^-2 nm^-1"},
      {"ozone", [](AtmosphereParams& p) { p.ozone->absorption_per_m.values[20] = 1e308; },
       "ozone.absorption_per_m.value[20] = 1e+308"},
      {"rayleigh",
       [](AtmosphereParams& p) {
         p.rayleigh->scattering_per_m = SpectrumSpec::power_law(1e-6, 1.0, -200.0);
       },
       "rayleigh.scattering_per_m.angstrom_exponent = -200"},
      {"rayleigh_zero",
       [](AtmosphereParams& p) {
         p.rayleigh->scattering_per_m = SpectrumSpec::power_law(0.0, 1.0, -200.0);
       },
       "rayleigh.scattering_per_m.angstrom_exponent = -200"},
      {"sun", [](AtmosphereParams& p) { p.sun_angular_radius_rad = 1e-30; },
       "sun_angular_radius_rad = 1e-30"},
  };
  for (const Case& c : cases) {
    const std::string params = write(c.name, c.edit);
    const CommandResult r = render("--backend gpu --size 16x16 --params " + shell_quote(params) +
                                   " -o " + shell_quote(out(c.name + ".pfm")));
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out(c.name + ".pfm"))) << c.name;
  }

  const std::string edges = write("edges", [](AtmosphereParams& p) {
    p.bottom_radius_m = 1e8;
    p.top_radius_m = 1.1e8;
    p.rayleigh->scattering_per_m = p.rayleigh->scattering_per_m.scaled(1e3);
    p.mie->scattering_per_m = p.mie->scattering_per_m.scaled(1e3);
    p.mie->extinction_per_m = p.mie->extinction_per_m.scaled(1e3);
    p.ozone->absorption_per_m = p.ozone->absorption_per_m.scaled(1e3);
    p.mie->g = 0.99;
    p.solar_irradiance = SpectrumSpec::constant(1e6);
    p.sun_angular_radius_rad = 1e-5;
  });
  for (const char* view : {"--sun-elevation 0 --altitude 0", "--sun-elevation 90 --altitude 1e9",
                           "--sun-elevation -90 --camera equirect --altitude 0"}) {
    const atmosphere::Image image = render_pfm(
        "--backend gpu --size 16x16 --params " + shell_quote(edges) + " " + view, "edges");
    ASSERT_GT(image.pixels.size(), 0u) << view;
    for (const glm::vec4& p : image.pixels) {
      ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b))
          << view << ": " << p.r << ", " << p.g << ", " << p.b;
    }
  }
}

}  // namespace
