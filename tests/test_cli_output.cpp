// Where the tools' output goes: stdout that cannot be written (/dev/full) fails
// every tool and subcommand, --help included, with exit 1 and "cannot write to
// stdout: <reason>" (a usage error keeps its 2); output files are written through
// symbolic links to their targets (the link stays a link), and a read-only output
// file is refused with exit 1 and left as it was, on every path that writes
// files: render -o, compare --report/--diff, the sweep's manifests and the demo's
// screenshot.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "atmosphere/image.h"
#include "atmosphere/image_io.h"
#include "support/cli_test.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;

const std::string kRenderExe = ATMOSPHERE_RENDER_EXE;
const std::string kDemoExe = ATMOSPHERE_DEMO_EXE;
const std::string kCompareExe = ATMOSPHERE_COMPARE_EXE;
const std::string& kFast = atmosphere_test::kFastReferenceFlags;
const std::string kNoSpace = "cannot write to stdout: No space left on device";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A file only its owner may read, and no one write.
std::string read_only_file(const std::string& path, const std::string& text) {
  write_text(path, text);
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  return path;
}

atmosphere::Image small_sky(float scale = 1.0f) {
  atmosphere::Image image(8, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 8; ++x) {
      image.at(x, y) = glm::vec4(scale * (1000.0f + 50.0f * static_cast<float>(x)), 2000.0f,
                                 3000.0f - 100.0f * static_cast<float>(y), 1.0f);
    }
  }
  return image;
}

class CliOutput : public atmosphere_test::CliTest {
 protected:
  CliOutput() : CliTest(kRenderExe, "cli_output", "atmosphere-render is not built") {}

  // Runs `args` with stdout on /dev/full and expects exit 1 and the message.
  void expect_stdout_failure(const std::string& args, const std::string& tool_exe = "") {
    const std::string exe = tool_exe.empty() ? kRenderExe : tool_exe;
    const CommandResult r =
        atmosphere_test::run_command(shell_quote(exe) + " " + args, scratch_, "/dev/full");
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(kNoSpace), std::string::npos) << args << "\n" << r.err;
  }

  std::vector<std::string> entries_of(const std::string& dir) const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(CliOutput, StdoutThatCannotBeWrittenFailsEverySubcommand) {
  // The image itself is written; the summary line is what is lost.
  expect_stdout_failure("render --camera equirect --size 8x4" + kFast + " -o " +
                        shell_quote(out("sky.png")));
  EXPECT_TRUE(atmosphere::read_png(out("sky.png")).ok());
  expect_stdout_failure("probe --view-zenith 80 --sun-zenith 60 --wavelengths 450,550,650");
  ASSERT_TRUE(atmosphere::write_pfm(out("a.pfm"), small_sky()).ok());
  expect_stdout_failure("compare " + shell_quote(out("a.pfm")) + " " + shell_quote(out("a.pfm")));
  // Images that differ (3) with their report lost: a failure, 1.
  ASSERT_TRUE(atmosphere::write_pfm(out("b.pfm"), small_sky(2.0f)).ok());
  expect_stdout_failure("compare " + shell_quote(out("a.pfm")) + " " + shell_quote(out("b.pfm")));
  write_text(out("spec.json"),
             R"({"camera": "equirect", "size": "8x4", "outputs": ["png"],
                 "axes": [{"field": "sun_elevation_deg", "values": [10, 20]}]})");
  expect_stdout_failure("sweep " + shell_quote(out("spec.json")) + " --dry-run");
  for (const std::string help : {"--help", "render --help", "probe --help", "bench --help",
                                 "compare --help", "sweep --help"}) {
    expect_stdout_failure(help);
  }
  // A usage error stays a usage error (2): it is the first thing to fix.
  const CommandResult usage = atmosphere_test::run_command(
      shell_quote(kRenderExe) + " render --size banana", scratch_, "/dev/full");
  EXPECT_EQ(usage.exit_code, 2) << usage.err;

  // The other tools: atmosphere-compare's printf output and atmosphere-demo's.
  if (!kCompareExe.empty()) expect_stdout_failure("--help", kCompareExe);
  if (!kDemoExe.empty()) expect_stdout_failure("--help", kDemoExe);

  // With stdout writable, nothing is lost to the buffering: the whole help text.
  const CommandResult help = run_tool("render --help", "", out("help.txt"));
  EXPECT_EQ(help.exit_code, 0) << help.err;
  EXPECT_NE(read_text(out("help.txt")).find("--output"), std::string::npos);
}

TEST_F(CliOutput, RenderWritesThroughALinkToItsTarget) {
  fs::create_directory(out("elsewhere"));
  write_text(out("elsewhere/sky.png"), "old");
  fs::create_symlink("elsewhere/sky.png", out("link.png"));
  const std::string view = "--camera equirect --size 8x4" + kFast;
  const CommandResult r = run_tool("render " + view + " -o " + shell_quote(out("link.png")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(out("link.png")));
  const auto png = atmosphere::read_png(out("elsewhere/sky.png"));
  ASSERT_TRUE(png.ok()) << png.message();
  EXPECT_EQ(png->width, 8);
  EXPECT_EQ(entries_of(out("elsewhere")), std::vector<std::string>{"sky.png"});

  // A dangling link creates its target.
  fs::create_symlink("elsewhere/new.pfm", out("dangling.pfm"));
  const CommandResult d = run_tool("render " + view + " -o " + shell_quote(out("dangling.pfm")));
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_TRUE(fs::is_symlink(out("dangling.pfm")));
  EXPECT_TRUE(atmosphere::read_pfm(out("elsewhere/new.pfm")).ok());
}

TEST_F(CliOutput, RenderRefusesAReadOnlyOutputWithExit1) {
  const std::string kept = read_only_file(out("kept.png"), "precious");
  const CommandResult r =
      run_tool("render --camera equirect --size 8x4" + kFast + " -o " + shell_quote(kept));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("kept.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(kept), "precious");
  EXPECT_EQ(entries(), std::vector<std::string>{"kept.png"});  // no temporary file

  // The way out the message gives: make it writable.
  fs::permissions(kept, fs::perms::owner_write, fs::perm_options::add);
  const CommandResult again =
      run_tool("render --camera equirect --size 8x4" + kFast + " -o " + shell_quote(kept));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(atmosphere::read_png(kept).ok());
}

TEST_F(CliOutput, CompareRefusesAReadOnlyReportOrDiff) {
  ASSERT_TRUE(atmosphere::write_pfm(out("a.pfm"), small_sky()).ok());
  const std::string images = shell_quote(out("a.pfm")) + " " + shell_quote(out("a.pfm"));
  const std::string report = read_only_file(out("report.json"), "{}");
  const CommandResult r = run_tool("compare " + images + " --report " + shell_quote(report));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--report"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(report), "{}");

  const std::string diff = read_only_file(out("diff.png"), "no");
  const CommandResult d = run_tool("compare " + images + " --diff " + shell_quote(diff));
  EXPECT_EQ(d.exit_code, 1) << d.err;
  EXPECT_NE(d.err.find("read-only"), std::string::npos) << d.err;
  EXPECT_EQ(read_text(diff), "no");
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.pfm", "diff.png", "report.json"}));
}

TEST_F(CliOutput, SweepRefusesAReadOnlyManifest) {
  write_text(out("spec.json"),
             R"({"camera": "equirect", "size": "8x4", "quality": "colour=rgb",
                 "outputs": ["pfm"],
                 "axes": [{"field": "sun_elevation_deg", "values": [10]}]})");
  fs::create_directory(out("run"));
  const std::string manifest = read_only_file(out("run/manifest.json"), "kept");
  const CommandResult r =
      run_tool("sweep " + shell_quote(out("spec.json")) + " -o " + shell_quote(out("run")));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("manifest.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(manifest), "kept");
  for (const std::string& name : entries_of(out("run"))) {
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
  }
}

TEST_F(CliOutput, DemoRefusesAReadOnlyScreenshot) {
  if (kDemoExe.empty()) GTEST_SKIP() << "atmosphere-demo is not built (needs GLFW and Dear ImGui)";
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb xauth; scripts/setup.sh)";
  }
  const std::string shot = read_only_file(out("shot.png"), "kept");
  const CommandResult r = atmosphere_test::run_command(
      "xvfb-run -a -s '-screen 0 160x90x24' " + shell_quote(kDemoExe) +
          " --size 160x90 --frames 1 --quality fast --screenshot " + shell_quote(shot),
      scratch_);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(shot), "kept");
}

}  // namespace
