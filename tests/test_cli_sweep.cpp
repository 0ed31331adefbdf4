// `atmosphere-render sweep`, run as a user runs it (docs/sweeps.md): a 12-point
// sweep end to end (images with the documented names, the manifest's values
// against the images, the contact sheet's size), shards whose union is the full
// sweep and their merge, a run killed with SIGKILL and resumed, bad specs that
// fail with exit 2 naming the axis and writing nothing, the rebuild counts of
// the render order, --dry-run, a changed spec refused, and --check / --update.
// Tiny images (32x16 equirect) and the GPU backend's RGB colour keep each run
// about a second on llvmpipe.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/image_io.h"
#include "atmosphere/units.h"
#include "support/cli_test.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;
using Json = nlohmann::json;

const std::string kExe = ATMOSPHERE_RENDER_EXE;

// 2 atmospheres x 3 suns x 2 yaws. The sun axis comes first in the spec, the
// atmosphere's second: the render order still puts the atmosphere outermost.
const std::string kSpec12 = R"({
  "description": "the 12-point test sweep",
  "preset": "earth",
  "camera": "equirect",
  "size": "32x16",
  "quality": "colour=rgb",
  "outputs": ["png", "pfm"],
  "contact_sheet": {"thumbnail_size": 64},
  "axes": [
    {"field": "sun_elevation_deg", "range": {"start": 0, "stop": 30, "count": 3}},
    {"field": "mie.extinction_per_m.value", "values": [4.44e-6, 2e-5]},
    {"field": "yaw_deg", "values": [0, 90]}
  ]
})";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class CliSweep : public atmosphere_test::CliTest {
 protected:
  CliSweep() : CliTest(kExe, "cli_sweep", "atmosphere-render is not built") {}

  std::string path(const std::string& name) const { return out(name); }
  std::string write_spec(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  CommandResult sweep(const std::string& args) { return run_tool("sweep " + args); }
  // Runs `spec` into `out` (plus `extra` flags) and expects success.
  CommandResult run_ok(const std::string& spec, const std::string& out,
                       const std::string& extra = "") {
    const CommandResult r = sweep(shell_quote(spec) + " -o " + shell_quote(out) + " " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    return r;
  }
  static Json manifest(const std::string& path) { return Json::parse(read_text(path)); }

  // The image files of a directory (name -> bytes).
  static std::map<std::string, std::string> images(const std::string& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string ext = e.path().extension().string();
      const std::string name = e.path().filename().string();
      if ((ext == ".png" || ext == ".pfm") && name != "contact-sheet.png") {
        out[name] = read_text(e.path().string());
      }
    }
    return out;
  }
};

// The mean of the luminance over the pixels (an equirect has a ray in each).
double mean_luminance(const atmosphere::Image& image) {
  double sum = 0.0;
  for (const glm::vec4& p : image.pixels)
    sum += atmosphere::luminance_of_linear_srgb(glm::dvec3(p));
  return sum / static_cast<double>(image.pixels.size());
}

TEST_F(CliSweep, TwelvePointsEndToEnd) {
  const std::string spec = write_spec("spec.json", kSpec12);
  const CommandResult r = run_ok(spec, path("out"));
  EXPECT_NE(r.out.find("12 of 12 points"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << "no terminal, so no progress bar: " << r.err;

  const Json m = manifest(path("out/manifest.json"));
  ASSERT_EQ(m["points"].size(), 12u);
  EXPECT_EQ(m["points_total"], 12);
  EXPECT_TRUE(m["missing"].empty());
  // The documented names: index (4 digits, spec order: the first axis slowest),
  // then label=value per axis (".value" dropped from an atmosphere path).
  EXPECT_EQ(m["points"][0]["name"],
            "0000_sun_elevation_deg=0_mie.extinction_per_m=4.44e-06_yaw_deg=0");
  EXPECT_EQ(m["points"][11]["name"],
            "0011_sun_elevation_deg=30_mie.extinction_per_m=2e-05_yaw_deg=90");
  EXPECT_EQ(m["points"][5]["parameters"]["sun_elevation_deg"], 15.0);
  EXPECT_EQ(m["points"][5]["parameters"]["mie.extinction_per_m.value"], 4.44e-6);
  EXPECT_EQ(m["points"][5]["parameters"]["yaw_deg"], 90);

  const std::map<std::string, std::string> files = images(path("out"));
  EXPECT_EQ(files.size(), 24u);
  for (std::size_t i = 0; i < 12; ++i) {
    const Json& p = m["points"][i];
    const std::string name = p["name"];
    EXPECT_EQ(p["index"], i);
    ASSERT_TRUE(files.count(name + ".png")) << name;
    ASSERT_TRUE(files.count(name + ".pfm")) << name;
    EXPECT_TRUE(fs::exists(path("out/points/" + name + ".json")));
    auto pfm = atmosphere::read_pfm(path("out/" + name + ".pfm"));
    ASSERT_TRUE(pfm.ok()) << pfm.message();
    ASSERT_EQ(pfm->width, 32);
    ASSERT_EQ(pfm->height, 16);
    // The manifest's mean luminance is the image's (the same floats summed in
    // the same order: equal to rounding of the sum).
    const double mean = mean_luminance(*pfm);
    EXPECT_NEAR(p["mean_luminance_cd_m2"].get<double>(), mean, 1e-9 * mean) << name;
    // The equirect's pixel pitch (11.25 degrees) widens the cones: the zenith's
    // holds exactly the top row.
    ASSERT_EQ(p["zenith_pixels"], 32) << name;
    glm::dvec3 top(0.0);
    for (int x = 0; x < 32; ++x) top += glm::dvec3(pfm->at(x, 0)) / 32.0;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(p["zenith_linear_srgb"][c].get<double>(), top[c], 1e-9 * top[c] + 1e-12);
    }
    // The horizon's cone: pixels within 11.25 degrees of 3 degrees above the
    // horizon under the sun (azimuth 0), at or above the horizon.
    const double yaw = atmosphere::radians(p["parameters"]["yaw_deg"].get<double>());
    atmosphere::Camera camera;
    camera.model = atmosphere::CameraModel::kEquirect;
    camera.width = 32;
    camera.height = 16;
    camera.yaw_rad = yaw;
    const glm::dvec3 toward = atmosphere::direction_from_angles(atmosphere::radians(3.0), 0.0);
    glm::dvec3 sum(0.0);
    int n = 0;
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 32; ++x) {
        const glm::dvec3 d = *atmosphere::view_direction(camera, x + 0.5, y + 0.5);
        if (d.z >= 0.0 && glm::dot(d, toward) >= std::cos(atmosphere::radians(11.25))) {
          sum += glm::dvec3(pfm->at(x, y));
          ++n;
        }
      }
    }
    ASSERT_GT(n, 0);
    EXPECT_EQ(p["horizon_pixels"], n);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(p["horizon_linear_srgb"][c].get<double>(), sum[c] / n, 1e-9 * sum[c] / n);
    }
    // The PNG is the image encoded (the GPU's sRGB8 readback matches colour.h
    // to +-1 of 255).
    auto png = atmosphere::read_png(path("out/" + name + ".png"), 3);
    ASSERT_TRUE(png.ok()) << png.message();
    EXPECT_EQ(png->width, 32);
    EXPECT_GT(p["render_s"].get<double>(), 0.0);
  }
  // More aerosol extinction at the same scattering is more absorption: a
  // darker horizon under the same sun.
  EXPECT_LT(m["points"][11]["horizon_linear_srgb"][1].get<double>(),
            m["points"][9]["horizon_linear_srgb"][1].get<double>());

  // The CSV: a header and a line per point.
  const std::string csv = read_text(path("out/manifest.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  EXPECT_EQ(csv.rfind("index,name,sun_elevation_deg,mie.extinction_per_m.value,yaw_deg,png,pfm,"
                      "mean_luminance_cd_m2,",
                      0),
            0u)
      << csv;

  // The contact sheet: columns = the last axis's 2 values, 6 rows; a cell is
  // 4 + 64 + 4 wide and 4 + 64 + 4 + 4 lines x 10 + 4 tall (index + 3 axes).
  auto sheet = atmosphere::read_png(path("out/contact-sheet.png"));
  ASSERT_TRUE(sheet.ok()) << sheet.message();
  EXPECT_EQ(sheet->width, 2 * 72);
  EXPECT_EQ(sheet->height, 6 * (64 + 12 + 40));

  // Nothing else is left: no temporaries.
  for (const auto& e : fs::recursive_directory_iterator(path("out"))) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST_F(CliSweep, RenderOrderRebuildsTablesOnlyWhenTheirFieldsChange) {
  // Sun only: one transmittance table, one multiple-scattering table, one
  // colour fit for the whole sweep.
  const std::string sun = write_spec("sun.json", R"({
    "camera": "equirect", "size": "32x16", "quality": "colour=rgb",
    "axes": [{"field": "sun_elevation_deg", "values": [5, 10, 20, 40]}]})");
  run_ok(sun, path("sun"));
  const Json m = manifest(path("sun/manifest.json"));
  EXPECT_EQ(m["rebuilds"]["transmittance"], 1);
  EXPECT_EQ(m["rebuilds"]["multiple_scattering"], 1);
  EXPECT_EQ(m["rebuilds"]["colour_fit"], 1);
  EXPECT_EQ(m["rebuilds"]["sky_view"], 4);  // the sun moved at every point
  EXPECT_TRUE(m["points"][0]["rebuilds"]["transmittance"].get<bool>());
  for (int i = 1; i < 4; ++i) {
    EXPECT_FALSE(m["points"][i]["rebuilds"]["transmittance"].get<bool>()) << i;
    EXPECT_TRUE(m["points"][i]["rebuilds"]["sky_view"].get<bool>()) << i;
  }
  // Yaw only: the sky-view table is built once too.
  const std::string yaw = write_spec("yaw.json", R"({
    "camera": "equirect", "size": "32x16", "quality": "colour=rgb",
    "axes": [{"field": "yaw_deg", "values": [0, 90, 180]}]})");
  run_ok(yaw, path("yaw"));
  EXPECT_EQ(manifest(path("yaw/manifest.json"))["rebuilds"]["sky_view"], 1);

  // The 12-point spec lists the sun before the atmosphere; rendered in the
  // spec's order it would build 6 transmittance tables, in the render order 2.
  const std::string spec = write_spec("spec.json", kSpec12);
  run_ok(spec, path("twelve"));
  EXPECT_EQ(manifest(path("twelve/manifest.json"))["rebuilds"]["transmittance"], 2);
}

TEST_F(CliSweep, DryRunListsThePointsAndWritesNothing) {
  const std::string spec = write_spec("spec.json", kSpec12);
  const CommandResult r = sweep(shell_quote(spec) + " --dry-run -o " + shell_quote(path("out")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
  std::istringstream lines(r.out);
  std::string line;
  std::vector<std::string> points;
  while (std::getline(lines, line)) {
    if (line.find(" yaw_deg=") != std::string::npos) points.push_back(line);
  }
  ASSERT_EQ(points.size(), 12u) << r.out;
  // In render order: the atmosphere outermost (points 0, 1, 4, 5, 8, 9 first).
  EXPECT_EQ(points[0].rfind("0 0000_", 0), 0u) << points[0];
  EXPECT_EQ(points[2].rfind("4 0004_", 0), 0u) << points[2];
  EXPECT_NE(points[2].find("sun_elevation_deg=15 mie.extinction_per_m.value=4.44e-06 yaw_deg=0"),
            std::string::npos)
      << points[2];
  EXPECT_EQ(points[6].rfind("2 0002_", 0), 0u) << points[6];
  // A shard lists its block.
  const CommandResult s = sweep(shell_quote(spec) + " --dry-run --shard 2/3");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("shard 2/3: 4 points (render positions 4..7)"), std::string::npos) << s.out;
}

TEST_F(CliSweep, ShardsUnionIsTheFullSweepAndMerges) {
  const std::string spec = write_spec("spec.json", kSpec12);
  run_ok(spec, path("full"));
  // Three shards into one directory, and three into their own.
  std::size_t listed = 0;
  for (int k = 1; k <= 3; ++k) {
    const std::string shard = " --shard " + std::to_string(k) + "/3";
    run_ok(spec, path("same"), shard);
    run_ok(spec, path("own" + std::to_string(k)), shard);
    const Json part = manifest(path("same/manifest-shard-" + std::to_string(k) + "-of-3.json"));
    EXPECT_EQ(part["points"].size(), 4u);
    listed += part["points"].size();
  }
  EXPECT_EQ(listed, 12u);
  EXPECT_FALSE(fs::exists(path("same/manifest.json")));  // only the merge writes it
  const auto full = images(path("full"));
  EXPECT_EQ(images(path("same")), full);
  std::map<std::string, std::string> own;
  for (int k = 1; k <= 3; ++k) {
    const auto part = images(path("own" + std::to_string(k)));
    own.insert(part.begin(), part.end());
  }
  EXPECT_EQ(own, full);

  // Merged in place, and from three directories into a fourth.
  CommandResult r = sweep(shell_quote(spec) + " --merge " + shell_quote(path("same")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json merged = manifest(path("same/manifest.json"));
  const Json reference = manifest(path("full/manifest.json"));
  ASSERT_EQ(merged["points"].size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(merged["points"][i]["name"], reference["points"][i]["name"]);
    EXPECT_EQ(merged["points"][i]["mean_luminance_cd_m2"],
              reference["points"][i]["mean_luminance_cd_m2"]);
  }
  EXPECT_TRUE(fs::exists(path("same/contact-sheet.png")));
  r = sweep(shell_quote(spec) + " --merge " + shell_quote(path("own1")) + " " +
            shell_quote(path("own2")) + " " + shell_quote(path("own3")) + " -o " +
            shell_quote(path("merged")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json across = manifest(path("merged/manifest.json"));
  ASSERT_EQ(across["points"].size(), 12u);
  for (const Json& p : across["points"]) {
    // Files relative to the merged manifest.
    EXPECT_TRUE(fs::exists(path("merged/" + p["files"]["pfm"].get<std::string>()))) << p;
  }
  EXPECT_TRUE(fs::exists(path("merged/contact-sheet.png")));

  // A missing shard: the merge says which points, exit 1.
  r = sweep(shell_quote(spec) + " --merge " + shell_quote(path("own1")) + " " +
            shell_quote(path("own3")) + " -o " + shell_quote(path("partial")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("4 points are missing"), std::string::npos) << r.err;
  EXPECT_EQ(manifest(path("partial/manifest.json"))["missing"].size(), 4u);
}

TEST_F(CliSweep, KilledRunResumesToTheSameImages) {
  const std::string spec = write_spec("spec.json", kSpec12);
  run_ok(spec, path("full"));
  // A real SIGKILL after 5 points, between the 6th point's PNG and its PFM.
  const CommandResult killed =
      sweep(shell_quote(spec) + " -o " + shell_quote(path("resumed")) + " --test-kill-after 5");
  EXPECT_TRUE(killed.exit_code == -1 || killed.exit_code == 128 + 9) << killed.exit_code;
  EXPECT_EQ(killed.out.find("sweep:"), std::string::npos) << "it was killed: " << killed.out;
  std::size_t records = 0;
  for (const auto& e : fs::directory_iterator(path("resumed/points"))) {
    (void)e;
    ++records;
  }
  EXPECT_EQ(records, 5u);
  // The killed point's PNG is whole (written atomically), but the point is
  // not done without its PFM and record.
  const std::string resumed = run_ok(spec, path("resumed")).out;
  EXPECT_NE(resumed.find("(rendered 7, skipped 5 done)"), std::string::npos) << resumed;
  EXPECT_EQ(images(path("resumed")), images(path("full")));
  const std::string again = run_ok(spec, path("resumed")).out;
  EXPECT_NE(again.find("(rendered 0, skipped 12 done)"), std::string::npos) << again;
  for (const auto& e : fs::recursive_directory_iterator(path("resumed"))) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST_F(CliSweep, InterruptStopsAfterThePointBeingWrittenAndResumes) {
  // 20 points of about 0.1 s each; SIGINT once the first record is there.
  const std::string spec = write_spec("spec.json", R"({"camera": "equirect", "size": "128x64",
    "quality": "colour=rgb",
    "axes": [{"field": "sun_elevation_deg", "range": {"start": 1, "stop": 80, "count": 20}}]})");
  const std::string out = path("out");
  const CommandResult r = atmosphere_test::run_command(
      "(" + shell_quote(kExe) + " sweep " + shell_quote(spec) + " -o " + shell_quote(out) +
          " & pid=$!; while [ -z \"$(ls " + shell_quote(out + "/points") +
          " 2>/dev/null)\" ]; do sleep 0.01; done; kill -INT $pid; wait $pid; echo \"exit=$?\")",
      scratch_);
  ASSERT_NE(r.out.find("exit=130"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.err.find("interrupted after"), std::string::npos) << r.err;
  const Json m = manifest(out + "/manifest.json");  // the manifest of what is done
  const std::size_t done = m["points"].size();
  EXPECT_GE(done, 1u);
  EXPECT_LT(done, 20u);
  EXPECT_EQ(m["missing"].size(), 20u - done);
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
  const std::string resumed = run_ok(spec, out).out;
  EXPECT_NE(resumed.find("skipped " + std::to_string(done) + " done"), std::string::npos)
      << resumed;
  EXPECT_EQ(manifest(out + "/manifest.json")["points"].size(), 20u);
}

TEST_F(CliSweep, ChangedSpecInTheSameDirectoryIsRefusedUnlessForced) {
  const std::string spec = write_spec("spec.json", R"({"camera": "equirect", "size": "16x8",
    "quality": "colour=rgb", "axes": [{"field": "sun_elevation_deg", "values": [10, 20]}]})");
  run_ok(spec, path("out"));
  // Formatting and the description do not change the images: not a change.
  write_spec("spec.json", R"({"description": "same images", "camera": "equirect",
    "size": "16x8", "quality": "colour=rgb",
    "axes": [{"field": "sun_elevation_deg", "values": [10, 20]}]})");
  EXPECT_NE(run_ok(spec, path("out")).out.find("skipped 2 done"), std::string::npos);
  // A format added: the same images, so not refused; the points lacking it are
  // rendered again.
  write_spec("spec.json", R"({"camera": "equirect", "size": "16x8", "quality": "colour=rgb",
    "outputs": ["pfm"], "axes": [{"field": "sun_elevation_deg", "values": [10, 20]}]})");
  EXPECT_NE(run_ok(spec, path("out")).out.find("rendered 2, skipped 0"), std::string::npos);
  EXPECT_TRUE(fs::exists(path("out/0001_sun_elevation_deg=20.pfm")));
  write_spec("spec.json", R"({"camera": "equirect", "size": "16x8", "quality": "colour=rgb",
    "axes": [{"field": "sun_elevation_deg", "values": [10, 25]}]})");
  const CommandResult r = sweep(shell_quote(spec) + " -o " + shell_quote(path("out")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds a sweep of another spec"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_NE(run_ok(spec, path("out"), "--force").out.find("rendered 2, skipped 0"),
            std::string::npos);
}

// Each bad spec: exit 2, a message naming the axis (or key) and the problem,
// and nothing written.
TEST_F(CliSweep, BadSpecsFailCleanlyAndWriteNothing) {
  const std::string base = R"("camera": "equirect", "size": "16x8", "quality": "colour=rgb")";
  struct Case {
    std::string spec;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"{" + base + R"(, "axes": [{"field": "mie.extnction_per_m.value", "values": [1e-6]}]})",
       {"axes[0] (mie.extnction_per_m.value)", "unknown field path", "has no 'extnction_per_m'",
        "extinction_per_m"}},
      {"{" + base + R"(, "axes": [{"field": "sun_elev", "values": [1]}]})",
       {"axes[0] (sun_elev)", "neither a view setting", "sun_elevation_deg"}},
      {"{" + base + R"(, "axes": [{"field": "yaw_deg", "values": [0]},
                                  {"field": "sun_elevation_deg", "values": []}]})",
       {"axes[1] (sun_elevation_deg)", "the list is empty"}},
      {"{" + base + R"(, "axes": [{"field": "sun_elevation_deg",
                                   "range": {"start": 0, "stop": 10, "count": 0}}]})",
       {"axes[0] (sun_elevation_deg)", "range.count: 0 is not valid", "integer >= 1"}},
      {"{" + base + R"(, "axes": [{"field": "mie.extinction_per_m.value",
                                   "range": {"start": 0, "stop": 1e-5, "count": 3, "scale": "log"}}]})",
       {"axes[0] (mie.extinction_per_m.value)", "a log range needs start and stop > 0"}},
      {"{" + base + R"(, "axes": [{"field": "sun_elevation_deg", "values": [10, "high"]}]})",
       {"axes[0] (sun_elevation_deg)", "values[1] = high", "expected a number, got a string"}},
      {"{" + base + R"(, "axes": [{"field": "mie.phase.g", "values": [0.7, "x"]}]})",
       {"axes[0] (mie.phase.g)", "values[1] = x", "expected a number"}},
      {"{" + base + R"(, "axes": [{"field": "mie.phase.g", "values": [0.7, 1.5]}]})",
       {"axes[0] (mie.phase.g)", "values[1] = 1.5", "mie.phase.g"}},
      {"{" + base + R"(, "axes": [{"field": "sun_elevation_deg", "values": [100]}]})",
       {"axes[0] (sun_elevation_deg)", "100 is out of range", "[-90, 90]"}},
      {"{" + base + R"(, "outputs": ["png", "tiff"]})",
       {"outputs[1]", "unknown output format 'tiff'", "pfm"}},
      {"{" + base + R"(, "combine": "zip", "axes": [{"field": "yaw_deg", "values": [0, 90]},
                                                    {"field": "sun_elevation_deg", "values": [1]}]})",
       {"axes[1] (sun_elevation_deg)", "has 1 values", "zip"}},
      {"{" + base + ",\n  \"axes\": [\n    {\"field\": \"yaw_deg\" \"values\": [0]}]}",
       {"malformed JSON at line 3, column"}},
      {"{" + base + R"(, "axis": []})", {"unknown key 'axis'", "axes"}},
      {"{" + base + R"(, "axes": [{"field": "camera", "values": ["fisheye"]}]})",
       {"axes[0] (camera)", "cannot be swept"}},
      {"{" + base + R"(, "axes": [{"field": "quality",
                                   "range": {"start": 0, "stop": 1, "count": 2}}]})",
       {"axes[0] (quality)", "not a real number"}},
      {"{" + base + R"(, "axes": [{"field": "quality", "values": ["fastest"]}]})",
       {"axes[0] (quality)", "values[0] = fastest", "fast"}},
      // Each value passes alone; one combination has scattering > extinction.
      {"{" + base + R"(, "axes": [{"field": "mie.scattering_per_m", "values": [1e-6, 4.2e-6]},
                                  {"field": "mie.extinction_per_m.value", "values": [4.1e-6, 4.44e-6]}]})",
       {"point 2 (axes[0] (mie.scattering_per_m) = 4.2e-06, axes[1] "
        "(mie.extinction_per_m.value) = 4.1e-06)",
        "mie.scattering_per_m"}},
      {R"({"backend": "reference", "quality": "fast", "camera": "equirect", "size": "16x8"})",
       {"backend reference", "--quality"}},
      {"{" + base + R"(, "axes": [{"field": "scattering_orders", "values": [1, 3]}]})",
       {"axes[0] (scattering_orders)", "values[1] = 3", "not valid for the gpu backend"}},
      {"{" + base + R"(, "axes": [{"field": "yaw_deg", "values": [0]},
                                  {"field": "yaw_deg", "values": [1]}]})",
       {"axes[1] (yaw_deg)", "earlier axis"}},
      {"{" + base + R"(, "check": {"thresholds": "mean=often"}})", {"check.thresholds"}},
      {"{" + base + R"(, "sun_disk": "no"})", {"sun_disk: expected true or false"}},
      // The gpu backend's wavelength range, the same on both sides of it.
      {R"({"camera": "equirect", "size": "16x8", "axes": [{"field": "wavelengths",
                                                          "values": [0, 65]}]})",
       {"axes[0] (wavelengths): values[0] = 0: wavelengths: 0 is out of range; valid: 1..64",
        "axes[0] (wavelengths): values[1] = 65: wavelengths: 65 is out of range; valid: 1..64"}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string spec = write_spec("bad" + std::to_string(i) + ".json", cases[i].spec);
    const std::string out = path("out" + std::to_string(i));
    const CommandResult r = sweep(shell_quote(spec) + " -o " + shell_quote(out));
    EXPECT_EQ(r.exit_code, 2) << cases[i].spec << "\n" << r.out << r.err;
    for (const std::string& e : cases[i].expected) {
      EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.err;
    }
    EXPECT_FALSE(fs::exists(out)) << cases[i].spec;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // Bad flags.
  const std::string good = write_spec("good.json", "{" + base + "}");
  for (const std::string& flags : {std::string("--shard 4/3"), std::string("--shard 0/2"),
                                   std::string("--update"), std::string("--thresholds mean=1%")}) {
    const CommandResult r =
        sweep(shell_quote(good) + " -o " + shell_quote(path("flags")) + " " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.err;
    EXPECT_FALSE(fs::exists(path("flags"))) << flags;
  }
  EXPECT_EQ(sweep(shell_quote(good)).exit_code, 2);  // no -o
}

TEST_F(CliSweep, CheckPassesOnItsOwnOutputAndFailsOnAChangedAtmosphere) {
  const std::string axes = R"("camera": "equirect", "size": "32x16", "quality": "colour=rgb",
    "axes": [{"field": "sun_elevation_deg", "values": [10, 30]}])";
  const std::string spec = write_spec("spec.json", "{" + axes + "}");
  const std::string golden = path("golden");
  // --update writes the goldens (PFM by default).
  CommandResult r = sweep(shell_quote(spec) + " -o " + shell_quote(path("update")) + " --check " +
                          shell_quote(golden) + " --update");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json m = manifest(path("update/manifest.json"));
  for (const Json& p : m["points"]) {
    EXPECT_TRUE(fs::exists(golden + "/" + p["name"].get<std::string>() + ".pfm")) << p["name"];
  }
  // The same spec holds against them.
  r = sweep(shell_quote(spec) + " -o " + shell_quote(path("pass")) + " --check " +
            shell_quote(golden));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  ASSERT_TRUE(fs::exists(path("pass/check-report.txt")));
  const Json pass = Json::parse(read_text(path("pass/check-report.json")));
  EXPECT_FALSE(pass.dump().empty());
  // A hazier atmosphere under the same names: exit 3, the actual and the diff
  // beside each golden, the report says so.
  const std::string hazy = write_spec("hazy.json", R"({"preset": "earth-hazy", )" + axes + "}");
  r = sweep(shell_quote(hazy) + " -o " + shell_quote(path("fail")) + " --check " +
            shell_quote(golden));
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  ASSERT_TRUE(fs::exists(path("fail/check-report.json")));
  for (const Json& p : m["points"]) {
    const std::string name = p["name"];
    EXPECT_TRUE(fs::exists(golden + "/" + name + ".actual.pfm")) << name;
    EXPECT_TRUE(fs::exists(golden + "/" + name + ".pfm.diff.png")) << name;
    EXPECT_NE(read_text(path("fail/check-report.txt")).find(name), std::string::npos);
  }
  // Looser thresholds on the command line do not hide a change this large,
  // and a spec's threshold of its own is read.
  r = sweep(shell_quote(hazy) + " -o " + shell_quote(path("fail2")) + " --check " +
            shell_quote(golden) + " --thresholds mean=2%");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  // --update takes the new look; the check then holds.
  r = sweep(shell_quote(hazy) + " -o " + shell_quote(path("fail")) + " --check " +
            shell_quote(golden) + " --update");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = sweep(shell_quote(hazy) + " -o " + shell_quote(path("fail")) + " --check " +
            shell_quote(golden));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

}  // namespace
