// `atmosphere-render render` writing HDR files and environment maps, run as a
// user runs it: -o .exr and .hdr hold the .pfm's values (exactly, and within the
// RGBE bound); --camera cubemap writes the cross, --cubemap-faces its six faces
// (the cross's cells, bit for bit) on both backends, --sh-irradiance the
// spherical-harmonic coefficients of the image it wrote; bad combinations exit
// with 2 and a message and leave nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/environment_map.h"
#include "atmosphere/image_io.h"
#include "atmosphere/spherical_harmonics.h"
#include "atmosphere/units.h"
#include "support/cli_test.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kExe = ATMOSPHERE_RENDER_EXE;
const std::string& kFast = atmosphere_test::kFastReferenceFlags;

class CliEnvironment : public atmosphere_test::CliTest {
 protected:
  CliEnvironment() : CliTest(kExe, "cli_environment", "atmosphere-render is not built") {}
  CommandResult render(const std::string& args) { return run_tool("render " + args); }
  atmosphere::Image read(const std::string& name) {
    auto image = atmosphere::read_image(out(name));
    EXPECT_TRUE(image.ok()) << image.message();
    return image.ok() ? *image : atmosphere::Image();
  }
};

TEST_F(CliEnvironment, ExrAndHdrHoldThePfmsValues) {
  const std::string view = "--camera equirect --size 32x16 --sun-elevation 20" + kFast;
  for (const char* name : {"sky.pfm", "sky.exr", "sky.hdr"}) {
    const CommandResult r = render(view + " -o " + shell_quote(out(name)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(name), std::string::npos) << r.out;
  }
  const atmosphere::Image pfm = read("sky.pfm");
  const atmosphere::Image exr = read("sky.exr");
  const atmosphere::Image hdr = read("sky.hdr");
  ASSERT_EQ(exr.pixels.size(), pfm.pixels.size());
  ASSERT_EQ(hdr.pixels.size(), pfm.pixels.size());
  EXPECT_EQ(exr.pixels, pfm.pixels);  // the reference is deterministic; EXR is exact
  for (size_t i = 0; i < pfm.pixels.size(); ++i) {
    const glm::vec4& p = pfm.pixels[i];
    int e = 0;
    (void)std::frexp(std::max({p.r, p.g, p.b}), &e);
    // image_io.h's RGBE bound: half a step of 2^e / 256, plus float rounding.
    const double bound = (0.5 + 1.0 / 32768.0) * std::ldexp(1.0, e - 8) + 1e-6 * p.g;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(hdr.pixels[i][c], p[c], bound) << i;
  }
}

TEST_F(CliEnvironment, CubemapWritesTheCrossOnBothBackends) {
  for (const std::string backend : {"reference", "gpu"}) {
    const std::string args =
        "--camera cubemap --size 64x48 --sun-elevation 15" +
        (backend == "reference" ? kFast : std::string(" --backend gpu --wavelengths 8"));
    const std::string name = backend + ".exr";
    const CommandResult r = render(args + " -o " + shell_quote(out(name)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("64x48 cubemap"), std::string::npos) << r.out;
    const atmosphere::Image cross = read(name);
    ASSERT_EQ(cross.width, 64);
    ASSERT_EQ(cross.height, 48);
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 64; ++x) {
        const bool ray = atmosphere::cross_face(x / 16, y / 16) >= 0;
        EXPECT_EQ(cross.at(x, y).a, ray ? 1.0f : 0.0f) << backend << " " << x << "," << y;
        if (ray) {
          EXPECT_GT(cross.at(x, y).g, 0.0f) << backend << " " << x << "," << y;
        }
      }
    }
    // The zenith (+Y, the top cell) is bluer than the horizon band.
    const glm::vec4 zenith = cross.at(24, 8);
    EXPECT_GT(zenith.b / zenith.r, cross.at(24, 23).b / cross.at(24, 23).r) << backend;
  }
}

TEST_F(CliEnvironment, CubemapFacesAreTheCrossCells) {
  for (const std::string backend : {"reference", "gpu"}) {
    const std::string args =
        "--camera cubemap --size 32x24" +
        (backend == "reference" ? kFast : std::string(" --backend gpu --wavelengths 8"));
    ASSERT_EQ(render(args + " -o " + shell_quote(out(backend + ".pfm"))).exit_code, 0);
    const CommandResult r =
        render(args + " --cubemap-faces -o " + shell_quote(out(backend + "_faces.pfm")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(backend + "_faces_{px,nx,py,ny,pz,nz}.pfm"), std::string::npos) << r.out;
    const auto faces = atmosphere::split_cross(read(backend + ".pfm"));
    for (int face = 0; face < atmosphere::kCubeFaceCount; ++face) {
      const std::string name =
          backend + "_faces_" + atmosphere::cube_face_name(face) + std::string(".pfm");
      const atmosphere::Image image = read(name);
      ASSERT_EQ(image.width, 8) << name;
      ASSERT_EQ(image.height, 8) << name;
      EXPECT_EQ(image.pixels, faces[static_cast<size_t>(face)].pixels) << name;
    }
  }
  // 2 crosses + 12 faces, no file named after -o itself.
  EXPECT_EQ(entries().size(), 14u);
  EXPECT_FALSE(fs::exists(out("gpu_faces.pfm")));
}

TEST_F(CliEnvironment, ShIrradianceIsTheProjectionOfTheImage) {
  for (const char* camera : {"equirect", "cubemap"}) {
    const std::string size = std::string(camera) == "equirect" ? "64x32" : "64x48";
    const std::string image_name = std::string(camera) + ".exr";
    const std::string sh_name = std::string(camera) + ".json";
    const CommandResult r =
        render(std::string("--camera ") + camera + " --size " + size + kFast + " -o " +
               shell_quote(out(image_name)) + " --sh-irradiance " + shell_quote(out(sh_name)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out(sh_name));
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j.at("irradiance").size(), 9u);
    ASSERT_EQ(j.at("radiance").size(), 9u);
    EXPECT_EQ(j.at("camera"), camera);
    EXPECT_NE(j.at("axes").get<std::string>().find("+y the zenith"), std::string::npos);

    // The same projection of the EXR it wrote (bit for bit the rendered floats).
    atmosphere::Camera cam;
    cam.model = std::string(camera) == "equirect" ? atmosphere::CameraModel::kEquirect
                                                  : atmosphere::CameraModel::kCubemap;
    cam.width = 64;
    cam.height = std::string(camera) == "equirect" ? 32 : 48;
    auto radiance =
        atmosphere::project_environment_map(read(image_name), cam, atmosphere::ShFrame::kCubeAxes);
    ASSERT_TRUE(radiance.ok()) << radiance.message();
    const atmosphere::ShCoefficients irradiance =
        atmosphere::sh_irradiance_from_radiance(*radiance);
    for (size_t k = 0; k < 9; ++k) {
      for (size_t c = 0; c < 3; ++c) {
        EXPECT_DOUBLE_EQ(j["radiance"][k][c].get<double>(), (*radiance)[k][static_cast<int>(c)]);
        EXPECT_DOUBLE_EQ(j["irradiance"][k][c].get<double>(), irradiance[k][static_cast<int>(c)]);
      }
    }
    const glm::dvec3 up = atmosphere::evaluate_sh(irradiance, {0.0, 1.0, 0.0});
    const glm::dvec3 down = atmosphere::evaluate_sh(irradiance, {0.0, -1.0, 0.0});
    EXPECT_DOUBLE_EQ(j["irradiance_up"][1].get<double>(), up.g);
    // The sky above gives more light than the ground below.
    EXPECT_GT(up.g, j["irradiance_down"][1].get<double>());
    EXPECT_DOUBLE_EQ(j["irradiance_down"][1].get<double>(), down.g);
  }
}

// A sun disk on a pixel's centre ray (equirect 64x32: pixel (28, 12) looks at
// azimuth and elevation 19.6875 degrees) is left out of the coefficients: that
// pixel is skipped, so they differ from those of the render without the disk
// (--no-sun-disk) by that one pixel's sky at most.
TEST_F(CliEnvironment, ShIrradianceLeavesTheSunDiskOut) {
  const std::string view =
      "--camera equirect --size 64x32 --sun-elevation 19.6875 --sun-azimuth 19.6875" + kFast;
  ASSERT_EQ(render(view + " -o " + shell_quote(out("disk.pfm")) + " --sh-irradiance " +
                   shell_quote(out("disk.json")))
                .exit_code,
            0);
  const CommandResult r = render(view + " --no-sun-disk -o " + shell_quote(out("sky.pfm")) +
                                 " --sh-irradiance " + shell_quote(out("sky.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("no sun disk"), std::string::npos) << r.out;
  const atmosphere::Image disk = read("disk.pfm");
  const atmosphere::Image sky = read("sky.pfm");
  EXPECT_GT(disk.at(28, 12).g, 1000.0f * sky.at(28, 12).g);  // the disk is drawn there
  std::ifstream a(out("disk.json")), b(out("sky.json"));
  const nlohmann::json with_disk = nlohmann::json::parse(a);
  const nlohmann::json without = nlohmann::json::parse(b);
  EXPECT_EQ(with_disk["sun"]["disk_pixels_skipped"], 1);
  EXPECT_EQ(without["sun"]["disk_pixels_skipped"], 0);
  EXPECT_EQ(with_disk["sun"]["in_coefficients"], false);
  // The sun's direction in cube axes: (cos e cos a, sin e, -cos e sin a).
  const double e = atmosphere::radians(19.6875);
  EXPECT_NEAR(with_disk["sun"]["direction"][1].get<double>(), std::sin(e), 1e-12);
  EXPECT_NEAR(with_disk["sun"]["direction"][2].get<double>(), -std::cos(e) * std::sin(e), 1e-12);
  // One pixel's share of E(n): L Omega sum_k A_l |Y_k(w)| |Y_k(n)| <= L Omega sum_l
  // A_l (2 l + 1) / (4 pi) = 1.0625 L Omega (Cauchy-Schwarz within each band and
  // the addition theorem, sum_m Y_lm(w)^2 = (2 l + 1) / (4 pi)).
  atmosphere::Camera camera;
  camera.model = atmosphere::CameraModel::kEquirect;
  camera.width = 64;
  camera.height = 32;
  const double omega = *atmosphere::pixel_solid_angle(camera, 28, 12);
  const double share = 1.0625 * sky.at(28, 12).g * omega;
  for (const char* key : {"irradiance_up", "irradiance_down"}) {
    EXPECT_NEAR(with_disk[key][1].get<double>(), without[key][1].get<double>(), share) << key;
  }
  EXPECT_NE(with_disk["irradiance_up"][1].get<double>(), without["irradiance_up"][1].get<double>());
}

TEST_F(CliEnvironment, BadCombinationsExitWithTwoAndWriteNothing) {
  const std::string o = " -o " + shell_quote(out("x.exr")) + kFast;
  struct BadInput {
    std::string args;
    std::string message;
  };
  const std::vector<BadInput> cases = {
      {"--camera cubemap --size 100x100" + o, "is not a cubemap cross"},
      {"--camera cubemap --size 66x48" + o, "4N x 3N"},
      {"--camera cubemap --size 64x47" + o, "4N x 3N"},
      {"--camera equirect --cubemap-faces" + o, "--cubemap-faces needs --camera cubemap"},
      {"--cubemap-faces" + o, "--cubemap-faces needs --camera cubemap"},
      {"--camera fisheye --sh-irradiance " + shell_quote(out("sh.json")) + o,
       "--sh-irradiance needs"},
      {"--camera perspective --sh-irradiance " + shell_quote(out("sh.json")) + o,
       "equirect or --camera cubemap"},
      {"--camera cubemap --scene demo" + o, "--scene demo needs --camera perspective"},
      {"--camera cubemap -o " + shell_quote(out("x.tiff")) + kFast, ".exr"},
  };
  for (const BadInput& c : cases) {
    const CommandResult r = render(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  // An SH file that cannot be written fails before the render, with 1.
  const CommandResult missing = render("--camera cubemap --size 32x24 --sh-irradiance " +
                                       shell_quote(out("no/such/sh.json")) + o);
  EXPECT_EQ(missing.exit_code, 1) << missing.err;
  EXPECT_NE(missing.err.find("no/such/sh.json"), std::string::npos) << missing.err;
  EXPECT_TRUE(entries().empty());
}

TEST_F(CliEnvironment, HelpNamesTheFlagsAndTheDefaultSize) {
  const CommandResult r = render("--help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* text :
       {"--cubemap-faces", "--sh-irradiance", "1024x768 cubemap", ".exr", ".hdr", "cubemap"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
  }
}

}  // namespace
