// `atmosphere-render render`, run as a user runs it: small renders give valid PNG
// and PFM files that agree with each other, bad input exits with 2 and a message
// naming what is wrong, failures at run time exit with 1, and no failure leaves an
// output file (or a temporary one) behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kExe = ATMOSPHERE_RENDER_EXE;
// The reference backend with few wavelengths and quadrature nodes keeps each
// render well under a second.
const std::string kFast =
    " --backend reference --wavelengths 8 --view-samples 48 --shadow-samples 24 --threads 2";

class CliRender : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kExe.empty()) GTEST_SKIP() << "atmosphere-render is not built";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::path(ATMOSPHERE_TEST_OUTPUT_DIR) / "cli_render" / info->name()).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scratch_ = dir_ + ".scratch";
  }

  CommandResult render(const std::string& args) {
    return atmosphere_test::run_command(shell_quote(kExe) + " render " + args, scratch_);
  }
  std::string out(const std::string& name) const { return dir_ + "/" + name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string dir_;
  std::string scratch_;
};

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
      {"--wavelengths 0" + o, "--wavelengths"},
      {"--wavelengths many" + o, "--wavelengths"},
      {"--sun-elevation 91" + o, "--sun-elevation"},
      {"--sun-elevation nan" + o, "--sun-elevation"},
      {"--fov 0 --camera perspective" + o, "--fov"},
      {"--altitude -1" + o, "--altitude"},
      {"--exposure 0" + o, "--exposure"},
      {"--backend reference --view-samples 0" + o, "--view-samples"},
      {"--preset earth --params x.json" + o, "--params"},
      {"--params " + shell_quote(out("typo.json")) + o, "scale_heigth_m"},
      {"--params " + shell_quote(out("broken.json")) + o, "line"},
      {"--params " + shell_quote(out("missing.json")) + o, "missing.json"},
      {"-o " + shell_quote(out("sky.jpg")), ".pfm"},
      {"-o " + shell_quote(out("sky")), ".png"},
  };
  for (const BadInput& c : cases) {
    const CommandResult r = render(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
  EXPECT_EQ(entries(), (std::vector<std::string>{"broken.json", "typo.json"}));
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
        "--size", "--fov", "--yaw", "--pitch", "--exposure", "--backend", "--wavelengths", "-o"}) {
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  }
}

}  // namespace
