// `atmosphere-render compare REFERENCE TEST`, run as a user runs it, on small
// PFM, PNG, EXR and HDR files written here and on two renders: exit 0 when the
// thresholds hold, 3 when the images differ (values, sizes, view-ray masks), 2
// for usage errors (missing or unreadable files, unknown extensions, bad
// thresholds or flags) with a message naming the file or flag and what is valid,
// 1 when the report or the diff cannot be written; the printed statistics, the
// JSON report and the diff image.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "support/cli_test.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere::Image;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kExe = ATMOSPHERE_RENDER_EXE;

// A small sky-like radiance image (linear sRGB, cd m^-2), alpha 1 everywhere.
Image sky(int width = 16, int height = 12, float scale = 1.0f) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float t = static_cast<float>(y) / static_cast<float>(height - 1);
      image.at(x, y) =
          glm::vec4(scale * (900.0f + 1500.0f * t + 20.0f * static_cast<float>(x)),
                    scale * (1500.0f + 1500.0f * t), scale * (3000.0f + 800.0f * t), 1.0f);
    }
  }
  return image;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class CliCompare : public atmosphere_test::CliTest {
 protected:
  CliCompare() : CliTest(kExe, "cli_compare", "atmosphere-render is not built") {}
  // Writes `image` as dir/name (by the extension; a PNG at exposure 4e-4).
  std::string write(const std::string& name, const Image& image) {
    EXPECT_TRUE(atmosphere::write_image(out(name), image).ok()) << name;
    return out(name);
  }
  CommandResult compare(const std::string& a, const std::string& b, const std::string& flags = "") {
    return run_tool("compare " + shell_quote(a) + " " + shell_quote(b) + " " + flags);
  }
};

TEST_F(CliCompare, IdenticalImagesHoldInEveryFormat) {
  for (const char* ext : {".pfm", ".png", ".exr", ".hdr"}) {
    const std::string a = write(std::string("a") + ext, sky());
    const std::string b = write(std::string("b") + ext, sky());
    const CommandResult r = compare(a, b);
    EXPECT_EQ(r.exit_code, 0) << ext << "\n" << r.out << r.err;
    EXPECT_EQ(r.out.rfind("1 of 1 images hold the thresholds (mean=0.5%,p99=2%,mean_de=0.5,"
                          "p99_de=2,alpha_mismatches=0)\n",
                          0),
              0u)
        << r.out;
    EXPECT_NE(r.out.find("  pass  " + b + "  mean 0%  p99 0%  max 0%  mean_de 0  p99_de 0"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(std::string("(") + a +
                         (std::string(ext) == ".png" ? ", display values)" : ", radiance)")),
              std::string::npos)
        << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
}

TEST_F(CliCompare, ChangedImageExitsThreeWithItsStatistics) {
  const std::string a = write("a.pfm", sky());
  const std::string b = write("b.pfm", sky(16, 12, 1.03f));
  const CommandResult r = compare(a, b);
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("0 of 1 images hold"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  FAIL  " + b + "  mean 3%  p99 3%  max 3%"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("        mean relative luminance error 3% > 0.5%\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("        p99 relative luminance error 3% > 2%\n"), std::string::npos)
      << r.out;
  // compare writes no failure images of its own.
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.pfm", "b.pfm"}));

  // Thresholds that allow the change hold.
  const CommandResult loose = compare(a, b, "--thresholds p99=5%,mean=0.04");
  EXPECT_EQ(loose.exit_code, 0) << loose.out << loose.err;
  EXPECT_NE(loose.out.find("(mean=4%,p99=5%,mean_de=0.5,p99_de=2,alpha_mismatches=0)"),
            std::string::npos)
      << loose.out;
  // And the same in PNG display values: 3% more radiance is less on the display.
  const CommandResult png = compare(write("a.png", sky()), write("b.png", sky(16, 12, 1.03f)));
  EXPECT_EQ(png.exit_code, 3) << png.out << png.err;
  EXPECT_NE(png.out.find(", display values)"), std::string::npos) << png.out;
}

TEST_F(CliCompare, SizesAndMasksThatDifferExitThree) {
  const CommandResult size = compare(write("a.pfm", sky(16, 12)), write("b.pfm", sky(12, 16)));
  EXPECT_EQ(size.exit_code, 3) << size.out << size.err;
  EXPECT_NE(size.out.find("        size 12x16 differs from the golden's 16x12\n"),
            std::string::npos)
      << size.out;

  Image masked = sky();
  masked.at(0, 0) = glm::vec4(0.0f);
  masked.at(15, 0) = glm::vec4(0.0f);
  const CommandResult mask = compare(write("a.png", sky()), write("m.png", masked));
  EXPECT_EQ(mask.exit_code, 3) << mask.out << mask.err;
  EXPECT_NE(mask.out.find("alpha mismatches 2 > 0 (pixels with a view ray in one image only)"),
            std::string::npos)
      << mask.out;
  const CommandResult allowed =
      compare(out("a.png"), out("m.png"), "--thresholds alpha_mismatches=2");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.out << allowed.err;
}

TEST_F(CliCompare, FloatImageAgainstAPngIsEncodedAtTheExposure) {
  // b.png is the PNG of the image at exposure 2e-4: the PFM holds, at 2e-4 only.
  const std::string pfm = write("a.pfm", sky());
  ASSERT_TRUE(atmosphere::write_png(out("b.png"), sky(), 2e-4).ok());
  const CommandResult at = compare(out("b.png"), pfm, "--exposure 2e-4");
  EXPECT_EQ(at.exit_code, 0) << at.out << at.err;
  EXPECT_NE(at.out.find("mean 0%  p99 0%"), std::string::npos) << at.out;
  EXPECT_NE(at.out.find(", display values)"), std::string::npos) << at.out;
  const CommandResult other = compare(out("b.png"), pfm);  // the default 4e-4
  EXPECT_EQ(other.exit_code, 3) << other.out << other.err;
  const CommandResult swapped = compare(pfm, out("b.png"), "--exposure 2e-4");
  EXPECT_EQ(swapped.exit_code, 0) << swapped.out << swapped.err;
}

TEST_F(CliCompare, ReportAndDiffFiles) {
  const std::string a = write("a.pfm", sky());
  const std::string b = write("b.pfm", sky(16, 12, 1.1f));
  const CommandResult r = compare(
      a, b, "--report " + shell_quote(out("r.json")) + " --diff " + shell_quote(out("d.png")));
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("        wrote " + out("d.png") + "\n"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_text(out("r.json")));
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["snapshots"], 1);
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["thresholds"]["p99"], 0.02);
  const auto& result = j["results"][0];
  EXPECT_EQ(result["name"], b);
  EXPECT_EQ(result["golden"], a);
  EXPECT_TRUE(result["actual"].is_null());
  EXPECT_EQ(result["diff"], out("d.png"));
  EXPECT_EQ(result["compared"], "radiance");
  EXPECT_EQ(result["pixels"], 16 * 12);
  EXPECT_NEAR(result["mean_relative_luminance_error"].get<double>(), 0.1, 1e-6);
  EXPECT_FALSE(result["failures"].empty());
  // Every pixel is 10% off: five times the p99 threshold, red.
  auto diff = atmosphere::read_png(out("d.png"), 3);
  ASSERT_TRUE(diff.ok()) << diff.message();
  EXPECT_EQ(diff->width, 16);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(diff->at(4, 4)[i], i == 0 ? 255 : 0);

  // A passing compare writes them too (the diff all black).
  const CommandResult same = compare(
      a, a, "--report " + shell_quote(out("s.json")) + " --diff " + shell_quote(out("s.png")));
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(out("s.json")))["passed"], true);
  auto black = atmosphere::read_png(out("s.png"), 3);
  ASSERT_TRUE(black.ok()) << black.message();
  EXPECT_TRUE(std::all_of(black->pixels.begin(), black->pixels.end(),
                          [](std::uint8_t v) { return v == 0; }));
}

TEST_F(CliCompare, UsageErrorsExitTwoNamingTheProblem) {
  const std::string a = write("a.pfm", sky());
  {
    std::ofstream text(out("notes.txt"));
    text << "not an image\n";
    std::ofstream broken(out("broken.png"), std::ios::binary);
    broken << "\x89PNG\r\n";
  }
  struct Case {
    std::string a, b, flags, message;
  };
  const std::vector<Case> cases = {
      {a, out("missing.pfm"), "", "TEST: cannot read '" + out("missing.pfm") + "'"},
      {out("missing.png"), a, "", "REFERENCE: cannot read '" + out("missing.png") + "'"},
      {a, out("notes.txt"), "",
       "unknown image file extension '.txt'; valid: .png, .pfm, .exr, .hdr"},
      {a, out("broken.png"), "", "TEST: cannot read '" + out("broken.png") + "'"},
      {a, a, "--thresholds p99=5%,max=1",
       "--thresholds: thresholds 'p99=5%,max=1': unknown key 'max'"},
      {a, a, "--thresholds p99_de=2%", "p99_de=2%: a CIEDE2000 difference, not a percentage"},
      {a, a, "--thresholds ''", "--thresholds: thresholds: empty"},
      {a, a, "--diff " + shell_quote(out("d.jpg")),
       "--diff '" + out("d.jpg") + "': the diff image is a PNG"},
      {a, a, "--exposure 0", "--exposure"},
      {a, a, "--report " + shell_quote(out("x.png")) + " --diff " + shell_quote(out("x.png")),
       "--report and --diff name the same file"},
  };
  for (const Case& c : cases) {
    const CommandResult r = compare(c.a, c.b, c.flags);
    EXPECT_EQ(r.exit_code, 2) << c.flags << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.flags << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // One image, or three: CLI11's usage error.
  const CommandResult one =
      atmosphere_test::run_command(shell_quote(kExe) + " compare " + shell_quote(a), scratch_);
  EXPECT_EQ(one.exit_code, 2) << one.err;
  const CommandResult three =
      atmosphere_test::run_command(shell_quote(kExe) + " compare " + shell_quote(a) + " " +
                                       shell_quote(a) + " " + shell_quote(a),
                                   scratch_);
  EXPECT_EQ(three.exit_code, 2) << three.err;
  // Nothing was written.
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.pfm", "broken.png", "notes.txt"}));
}

TEST_F(CliCompare, UnwritableReportOrDiffExitsOne) {
  const std::string a = write("a.pfm", sky());
  const std::string nowhere = out("no-such-dir");
  const CommandResult report = compare(a, a, "--report " + shell_quote(nowhere + "/r.json"));
  EXPECT_EQ(report.exit_code, 1) << report.out << report.err;
  EXPECT_NE(report.err.find("--report: "), std::string::npos) << report.err;
  const CommandResult diff = compare(a, a, "--diff " + shell_quote(nowhere + "/d.png"));
  EXPECT_EQ(diff.exit_code, 1) << diff.out << diff.err;
  EXPECT_NE(diff.err.find("--diff: "), std::string::npos) << diff.err;
  EXPECT_FALSE(fs::exists(nowhere));
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.pfm"}));
}

TEST_F(CliCompare, TwoRendersOfAChangedSky) {
  // The reference backend at 32x32 with few wavelengths: a fraction of a second.
  const std::string fast =
      " render --backend reference --wavelengths 8 --view-samples 48 --shadow-samples 24 "
      "--threads 2 --size 32x32";
  const auto render = [&](const std::string& args, const std::string& name) {
    const CommandResult r = atmosphere_test::run_command(
        shell_quote(kExe) + fast + " " + args + " -o " + shell_quote(out(name)), scratch_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  render("--sun-elevation 30", "a.exr");
  render("--sun-elevation 30", "same.exr");
  render("--sun-elevation 32", "b.exr");
  const CommandResult same = compare(out("a.exr"), out("same.exr"));
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  const CommandResult moved = compare(out("a.exr"), out("b.exr"));
  EXPECT_EQ(moved.exit_code, 3) << moved.out << moved.err;
  EXPECT_NE(moved.out.find("p99 relative luminance error"), std::string::npos) << moved.out;
}

}  // namespace
