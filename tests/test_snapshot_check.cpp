// The snapshot check of atmosphere-render (demo/atmosphere_render/snapshot_check.h):
// thresholds parsed strictly from text and JSON; a check against float (PFM, EXR,
// HDR) and PNG goldens passes on its own golden, fails a changed image with the documented
// failure lines and writes the actual and diff images (the diff's colour scale as
// documented), reports a missing golden and a size mismatch; the text and JSON
// reports; and the derivation of the default thresholds: noise at ten times the
// golden tests' bound passes them for both kinds of golden, one 8-bit step costs
// what docs/snapshot_checks.md says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/image_compare.h"
#include "atmosphere/image_io.h"
#include "snapshot_check.h"

namespace atmosphere_render {
namespace {

namespace fs = std::filesystem;
using atmosphere::Image;

// --- Thresholds ----------------------------------------------------------------------

bool same(const SnapshotThresholds& a, const SnapshotThresholds& b) {
  return a.mean == b.mean && a.p99 == b.p99 && a.mean_de == b.mean_de && a.p99_de == b.p99_de &&
         a.alpha_mismatches == b.alpha_mismatches;
}

TEST(SnapshotThresholds, EachKeyParsesAndTheRestKeepTheBase) {
  SnapshotThresholds base;
  base.mean = 0.1;
  base.p99 = 0.2;
  base.mean_de = 3.0;
  base.p99_de = 4.0;
  base.alpha_mismatches = 5;
  struct Case {
    const char* text;
    double SnapshotThresholds::*field;
    double value;
  };
  for (const Case& c : {Case{"mean=1%", &SnapshotThresholds::mean, 0.01},
                        Case{"mean=0.25", &SnapshotThresholds::mean, 0.25},
                        Case{"p99=5%", &SnapshotThresholds::p99, 0.05},
                        Case{"p99=0", &SnapshotThresholds::p99, 0.0},
                        Case{"mean_de=1", &SnapshotThresholds::mean_de, 1.0},
                        Case{"p99_de=2.5", &SnapshotThresholds::p99_de, 2.5}}) {
    auto t = parse_snapshot_thresholds(c.text, base);
    ASSERT_TRUE(t.ok()) << c.text << ": " << t.message();
    SnapshotThresholds expected = base;
    expected.*(c.field) = c.value;
    EXPECT_NEAR(t.value().*(c.field), c.value, 1e-15) << c.text;
    t.value().*(c.field) = c.value;  // exact for the comparison of the rest
    EXPECT_TRUE(same(*t, expected)) << c.text;
  }
  auto alpha = parse_snapshot_thresholds("alpha_mismatches=12", base);
  ASSERT_TRUE(alpha.ok()) << alpha.message();
  EXPECT_EQ(alpha->alpha_mismatches, 12);
  EXPECT_EQ(alpha->mean, 0.1);

  auto all = parse_snapshot_thresholds("mean=1%,p99=5%,mean_de=1,p99_de=2,alpha_mismatches=0");
  ASSERT_TRUE(all.ok()) << all.message();
  EXPECT_NEAR(all->mean, 0.01, 1e-15);
  EXPECT_NEAR(all->p99, 0.05, 1e-15);
  EXPECT_EQ(all->mean_de, 1.0);
  EXPECT_EQ(all->p99_de, 2.0);
  EXPECT_EQ(all->alpha_mismatches, 0);
}

TEST(SnapshotThresholds, DefaultsAreTheDocumentedOnesAndRoundTrip) {
  const SnapshotThresholds d;
  EXPECT_EQ(d.mean, 0.005);
  EXPECT_EQ(d.p99, 0.02);
  EXPECT_EQ(d.mean_de, 0.5);
  EXPECT_EQ(d.p99_de, 2.0);
  EXPECT_EQ(d.alpha_mismatches, 0);
  EXPECT_EQ(to_string(d), "mean=0.5%,p99=2%,mean_de=0.5,p99_de=2,alpha_mismatches=0");
  auto again = parse_snapshot_thresholds(to_string(d), SnapshotThresholds{0, 0, 0, 0, 7});
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_NEAR(again->mean, d.mean, 1e-15);
  EXPECT_NEAR(again->p99, d.p99, 1e-15);
  EXPECT_EQ(again->alpha_mismatches, 0);
}

TEST(SnapshotThresholds, BadTextIsRejectedNamingTheKey) {
  struct Case {
    const char* text;
    const char* message;
  };
  for (const Case& c : {
           Case{"", "empty"},
           Case{"mean", "'mean' is not key=value"},
           Case{"mean=1%,", "'' is not key=value"},
           Case{"max=1%",
                "unknown key 'max'; valid keys: mean, p99, mean_de, p99_de, "
                "alpha_mismatches"},
           Case{" mean=1%", "unknown key ' mean'"},
           Case{"mean=1%,mean=2%", "'mean' is given twice"},
           Case{"mean_de=1%", "mean_de=1%: a CIEDE2000 difference, not a percentage"},
           Case{"p99=-1%", "p99=-1% must be a finite number >= 0"},
           Case{"p99=abc", "p99=abc must be a finite number >= 0"},
           Case{"p99=", "p99= must be a finite number >= 0"},
           Case{"mean=inf", "mean=inf must be a finite number >= 0"},
           Case{"mean=nan", "mean=nan must be a finite number >= 0"},
           Case{"p99_de=1e999", "p99_de=1e999 must be a finite number >= 0"},
           Case{"alpha_mismatches=1.5", "alpha_mismatches=1.5 must be a whole number >= 0"},
           Case{"alpha_mismatches=-1", "alpha_mismatches=-1 must be a whole number >= 0"},
           Case{"alpha_mismatches=99999999999", "must be a whole number >= 0"},
       }) {
    auto t = parse_snapshot_thresholds(c.text);
    ASSERT_FALSE(t.ok()) << "'" << c.text << "' was accepted";
    EXPECT_NE(t.message().find(c.message), std::string::npos)
        << "'" << c.text << "': " << t.message();
  }
}

TEST(SnapshotThresholds, JsonObjectParses) {
  const auto json = nlohmann::json::parse(
      R"({"mean": "1%", "p99": 0.05, "mean_de": 1, "p99_de": 2.5, "alpha_mismatches": 3})");
  auto t = parse_snapshot_thresholds_json(json, "check");
  ASSERT_TRUE(t.ok()) << t.message();
  EXPECT_NEAR(t->mean, 0.01, 1e-15);
  EXPECT_EQ(t->p99, 0.05);
  EXPECT_EQ(t->mean_de, 1.0);
  EXPECT_EQ(t->p99_de, 2.5);
  EXPECT_EQ(t->alpha_mismatches, 3);

  SnapshotThresholds base;
  base.p99_de = 9.0;
  auto some = parse_snapshot_thresholds_json(nlohmann::json::parse(R"({"p99": "3%"})"), "c", base);
  ASSERT_TRUE(some.ok()) << some.message();
  EXPECT_NEAR(some->p99, 0.03, 1e-15);
  EXPECT_EQ(some->p99_de, 9.0);
  EXPECT_EQ(some->mean, base.mean);
}

TEST(SnapshotThresholds, BadJsonIsRejectedNamingTheKey) {
  struct Case {
    const char* json;
    const char* message;
  };
  for (const Case& c : {
           Case{"[1, 2]", "check: must be an object with the keys mean, p99"},
           Case{R"({"max": 1})", "check: unknown key 'max'; valid keys: mean, p99"},
           Case{R"({"mean": "abc"})", "check.mean: must be a number (a fraction) or a percentage"},
           Case{R"({"mean": "1"})", "check.mean: must be a number (a fraction) or a percentage"},
           Case{R"({"mean": "-1%"})", "check.mean: mean=-1% must be a finite number >= 0"},
           Case{R"({"p99": -0.5})", "check.p99: must be a finite number >= 0"},
           Case{R"({"p99_de": "2%"})", "check.p99_de: must be a number (CIEDE2000)"},
           Case{R"({"p99_de": true})", "check.p99_de: must be a number (CIEDE2000)"},
           Case{R"({"alpha_mismatches": 1.5})", "check.alpha_mismatches: must be a whole number"},
           Case{R"({"alpha_mismatches": -2})", "check.alpha_mismatches: must be a whole number"},
           Case{R"({"alpha_mismatches": "3"})", "check.alpha_mismatches: must be a whole number"},
       }) {
    auto t = parse_snapshot_thresholds_json(nlohmann::json::parse(c.json), "check");
    ASSERT_FALSE(t.ok()) << c.json << " was accepted";
    EXPECT_NE(t.message().find(c.message), std::string::npos) << c.json << ": " << t.message();
  }
}

// --- Checks --------------------------------------------------------------------------

// A small sky-like radiance image (linear sRGB, cd m^-2): bluish, brighter toward
// the bottom rows, with the four corner pixels outside the camera (alpha 0) so
// that the PNG keeps an alpha channel.
Image sky(int width = 24, int height = 16) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float t = static_cast<float>(y) / static_cast<float>(height - 1);
      const float s = static_cast<float>(x) / static_cast<float>(width - 1);
      image.at(x, y) = glm::vec4(900.0f + 1500.0f * t + 100.0f * s, 1500.0f + 1500.0f * t,
                                 3000.0f + 1000.0f * t - 200.0f * s, 1.0f);
    }
  }
  for (int x : {0, width - 1}) {
    for (int y : {0, height - 1}) image.at(x, y) = glm::vec4(0.0f);
  }
  return image;
}

// A golden directory of the test's own.
class SnapshotCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::path(ATMOSPHERE_TEST_OUTPUT_DIR) / "snapshot_check" / info->name()).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string dir_;
};

using Names = std::vector<std::string>;

TEST_F(SnapshotCheck, FailureImagePathsAreBesideTheGolden) {
  EXPECT_EQ(snapshot_actual_path("g/sun10.png"), "g/sun10.actual.png");
  EXPECT_EQ(snapshot_diff_path("g/sun10.png"), "g/sun10.png.diff.png");
  EXPECT_EQ(snapshot_actual_path("g/a.b/sun10.pfm"), "g/a.b/sun10.actual.pfm");
  EXPECT_EQ(snapshot_diff_path("g/a.b/sun10.pfm"), "g/a.b/sun10.pfm.diff.png");
}

TEST_F(SnapshotCheck, PassesOnItsOwnGoldenInEachFormat) {
  const Image image = sky();
  for (const char* name : {"a.pfm", "a.png", "a.exr", "a.hdr"}) {
    ASSERT_TRUE(update_snapshot(image, path(name)).ok());
    const SnapshotOutcome o = check_snapshot("a", image, path(name), {});
    EXPECT_TRUE(o.passed()) << name << ": " << snapshot_report_text({o}, {});
    EXPECT_EQ(o.display_values, std::string(name) == "a.png");
    EXPECT_EQ(o.difference.mean_relative_luminance_error, 0.0) << name;
    EXPECT_EQ(o.difference.max_relative_luminance_error, 0.0) << name;
    EXPECT_EQ(o.difference.max_delta_e2000, 0.0) << name;
    EXPECT_EQ(o.difference.alpha_mismatches, 0) << name;
    // PFM and HDR have no alpha: every pixel is compared; PNG and EXR keep the
    // corners out.
    const bool mask = std::string(name) == "a.png" || std::string(name) == "a.exr";
    EXPECT_EQ(o.difference.pixels, mask ? 24 * 16 - 4 : 24 * 16) << name;
    EXPECT_TRUE(o.actual_path.empty());
    EXPECT_TRUE(o.diff_path.empty());
  }
  EXPECT_EQ(entries(), (Names{"a.exr", "a.hdr", "a.pfm", "a.png"}));
}

TEST_F(SnapshotCheck, ChangedImageFailsAndWritesTheActualAndTheDiff) {
  const Image golden = sky();
  ASSERT_TRUE(update_snapshot(golden, path("a.pfm")).ok());
  // Rows 0-3 unchanged; rows 4-7 at 1.005 (a quarter of the p99 threshold); the
  // rest at 1.1 (five times it): 12 of 16 rows differ.
  Image actual = golden;
  for (int y = 4; y < actual.height; ++y) {
    const float scale = y < 8 ? 1.005f : 1.1f;
    for (int x = 0; x < actual.width; ++x) {
      glm::vec4& p = actual.at(x, y);
      p = glm::vec4(glm::vec3(p) * scale, p.w);
    }
  }
  const SnapshotOutcome o = check_snapshot("a", actual, path("a.pfm"), {});
  EXPECT_FALSE(o.passed());
  EXPECT_FALSE(o.golden_missing);
  EXPECT_FALSE(o.size_mismatch);
  EXPECT_TRUE(o.error.empty()) << o.error;
  // A PFM has no alpha: all 24 x 16 pixels count, the golden's corners black and
  // unchanged (0 error); 4 rows at 0.5%, 8 rows less 2 corners at 10%.
  EXPECT_NEAR(o.difference.mean_relative_luminance_error,
              (4 * 24 * 0.005 + (8 * 24 - 2) * 0.1) / (24 * 16), 1e-6);
  EXPECT_NEAR(o.difference.p99_relative_luminance_error, 0.1, 1e-5);
  ASSERT_EQ(o.failures.size(), 3u) << snapshot_report_text({o}, {});
  EXPECT_EQ(o.failures[0], "mean relative luminance error 5.07% > 0.5%");
  EXPECT_EQ(o.failures[1], "p99 relative luminance error 10% > 2%");
  EXPECT_EQ(o.failures[2].rfind("mean CIEDE2000 ", 0), 0u) << o.failures[2];
  EXPECT_NE(o.failures[2].find(" > 0.5"), std::string::npos) << o.failures[2];
  EXPECT_GT(o.difference.mean_delta_e2000, 0.5);
  EXPECT_LE(o.difference.p99_delta_e2000, 2.0);  // 10% brighter is < 2 CIEDE2000 here

  EXPECT_EQ(o.actual_path, path("a.actual.pfm"));
  EXPECT_EQ(o.diff_path, path("a.pfm.diff.png"));
  EXPECT_EQ(entries(), (Names{"a.actual.pfm", "a.pfm", "a.pfm.diff.png"}));
  auto written = atmosphere::read_pfm(o.actual_path);
  ASSERT_TRUE(written.ok()) << written.message();
  EXPECT_EQ(written->pixels[5 * 24 + 3], actual.pixels[5 * 24 + 3]);
  EXPECT_EQ(written->pixels[12 * 24 + 7], actual.pixels[12 * 24 + 7]);

  // The diff: black where equal, 1/4 of the way to yellow at a quarter of the
  // p99 threshold, red at 2x and above.
  auto diff = atmosphere::read_png(o.diff_path, 3);
  ASSERT_TRUE(diff.ok()) << diff.message();
  ASSERT_EQ(diff->width, 24);
  ASSERT_EQ(diff->height, 16);
  const auto rgb = [&](int x, int y) {
    const std::uint8_t* p = diff->at(x, y);
    return std::vector<int>{p[0], p[1], p[2]};
  };
  EXPECT_EQ(rgb(5, 2), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(rgb(5, 5), (std::vector<int>{64, 64, 0}));
  EXPECT_EQ(rgb(5, 12), (std::vector<int>{255, 0, 0}));

  // Fixed again: the check passes and removes the failure images.
  const SnapshotOutcome fixed = check_snapshot("a", golden, path("a.pfm"), {});
  EXPECT_TRUE(fixed.passed()) << snapshot_report_text({fixed}, {});
  EXPECT_EQ(entries(), (Names{"a.pfm"}));
}

TEST_F(SnapshotCheck, DiffColourScale) {
  Image reference(6, 1);
  for (auto& p : reference.pixels) p = glm::vec4(1000.0f, 1000.0f, 1000.0f, 1.0f);
  reference.pixels[5] = glm::vec4(0.0f);
  Image test = reference;
  // Relative errors 0, 0.01 (= scale: yellow), 0.015 (halfway to red), 0.04 (red);
  // a pixel with a ray in one image only (magenta); none in both (dark blue).
  test.pixels[1] *= glm::vec4(1.01f, 1.01f, 1.01f, 1.0f);
  test.pixels[2] *= glm::vec4(1.015f, 1.015f, 1.015f, 1.0f);
  test.pixels[3] *= glm::vec4(1.04f, 1.04f, 1.04f, 1.0f);
  test.pixels[4].w = 0.0f;
  const atmosphere::Srgb8Image d = snapshot_diff_image(test, reference, 0.01);
  const auto rgb = [&](int x) {
    const std::uint8_t* p = d.at(x, 0);
    return std::vector<int>{p[0], p[1], p[2]};
  };
  EXPECT_EQ(rgb(0), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(rgb(1), (std::vector<int>{255, 255, 0}));
  const std::vector<int> half = rgb(2);
  EXPECT_EQ(half[0], 255);
  EXPECT_NEAR(half[1], 128, 1);
  EXPECT_EQ(half[2], 0);
  EXPECT_EQ(rgb(3), (std::vector<int>{255, 0, 0}));
  EXPECT_EQ(rgb(4), (std::vector<int>{255, 0, 255}));
  EXPECT_EQ(rgb(5), (std::vector<int>{0, 0, 96}));
  // A scale of 0 (an exact match demanded): red wherever the error is > 0.
  const atmosphere::Srgb8Image exact = snapshot_diff_image(test, reference, 0.0);
  EXPECT_EQ(exact.at(0, 0)[0], 0);
  EXPECT_EQ(exact.at(1, 0)[0], 255);
  EXPECT_EQ(exact.at(1, 0)[1], 0);
}

TEST_F(SnapshotCheck, PngGoldenComparesDisplayValuesAtItsExposure) {
  const Image image = sky();
  ASSERT_TRUE(update_snapshot(image, path("a.png"), 2e-4).ok());
  // The same image at the golden's exposure passes; at another exposure its PNG
  // is another image.
  EXPECT_TRUE(check_snapshot("a", image, path("a.png"), {}, false, 2e-4).passed());
  const SnapshotOutcome other = check_snapshot("a", image, path("a.png"), {}, false, 4e-4);
  EXPECT_FALSE(other.passed());
  EXPECT_TRUE(other.display_values);
  EXPECT_EQ(other.difference.exposure, 0.0);  // display values: no tone map
  EXPECT_EQ(entries(), (Names{"a.png"}));     // write_failure_images = false

  // A pixel that leaves the camera's view is an alpha mismatch (the PNG keeps
  // the mask), allowed only by a threshold.
  Image masked = image;
  masked.at(3, 3).w = 0.0f;
  const SnapshotOutcome alpha = check_snapshot("a", masked, path("a.png"), {}, true, 2e-4);
  ASSERT_EQ(alpha.failures.size(), 1u) << snapshot_report_text({alpha}, {});
  EXPECT_EQ(alpha.failures[0], "alpha mismatches 1 > 0 (pixels with a view ray in one image only)");
  EXPECT_EQ(alpha.actual_path, path("a.actual.png"));
  auto written = atmosphere::read_png(alpha.actual_path, 4);
  ASSERT_TRUE(written.ok()) << written.message();
  EXPECT_EQ(written->at(3, 3)[3], 0);
  SnapshotThresholds one;
  one.alpha_mismatches = 1;
  EXPECT_TRUE(check_snapshot("a", masked, path("a.png"), one, true, 2e-4).passed());
  EXPECT_EQ(entries(), (Names{"a.png"}));
}

TEST_F(SnapshotCheck, SizeMismatchFailsWithoutADiff) {
  ASSERT_TRUE(update_snapshot(sky(24, 16), path("a.pfm")).ok());
  const SnapshotOutcome o = check_snapshot("a", sky(16, 16), path("a.pfm"), {});
  EXPECT_TRUE(o.size_mismatch);
  ASSERT_EQ(o.failures.size(), 1u);
  EXPECT_EQ(o.failures[0], "size 16x16 differs from the golden's 24x16");
  EXPECT_EQ(o.golden_width, 24);
  EXPECT_EQ(o.width, 16);
  EXPECT_EQ(o.actual_path, path("a.actual.pfm"));
  EXPECT_TRUE(o.diff_path.empty());
  EXPECT_EQ(entries(), (Names{"a.actual.pfm", "a.pfm"}));
  EXPECT_EQ(snapshot_exit_code({o}), kExitImagesDiffer);
}

TEST_F(SnapshotCheck, MissingGoldenFailsAndWritesTheActualOnlyIntoAnExistingDirectory) {
  const SnapshotOutcome o = check_snapshot("b", sky(), path("b.png"), {});
  EXPECT_TRUE(o.golden_missing);
  ASSERT_EQ(o.failures.size(), 1u);
  EXPECT_EQ(o.failures[0],
            "no golden image '" + path("b.png") + "' (run with --update to create it)");
  EXPECT_EQ(o.actual_path, path("b.actual.png"));
  EXPECT_EQ(entries(), (Names{"b.actual.png"}));

  const std::string typo = path("no-such-dir/b.png");
  const SnapshotOutcome lost = check_snapshot("b", sky(), typo, {});
  EXPECT_TRUE(lost.golden_missing);
  EXPECT_TRUE(lost.actual_path.empty());
  EXPECT_TRUE(lost.error.empty());
  EXPECT_FALSE(fs::exists(path("no-such-dir")));

  // --update creates the directory and the golden, and removes the leftovers.
  ASSERT_TRUE(update_snapshot(sky(), path("b.png")).ok());
  EXPECT_EQ(entries(), (Names{"b.png"}));
  ASSERT_TRUE(update_snapshot(sky(), typo).ok());
  EXPECT_TRUE(check_snapshot("b", sky(), typo, {}).passed());
}

TEST_F(SnapshotCheck, UnreadableGoldenFails) {
  {
    std::FILE* f = std::fopen(path("c.pfm").c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("PF\n2 2\n-1.0\n", f);  // a header and no pixels
    std::fclose(f);
  }
  const SnapshotOutcome o = check_snapshot("c", sky(), path("c.pfm"), {});
  ASSERT_EQ(o.failures.size(), 1u);
  EXPECT_EQ(o.failures[0].rfind("the golden cannot be read: ", 0), 0u) << o.failures[0];
  EXPECT_EQ(o.actual_path, path("c.actual.pfm"));
}

TEST_F(SnapshotCheck, ReportsNameEveryOutcome) {
  const Image image = sky();
  ASSERT_TRUE(update_snapshot(image, path("same.pfm")).ok());
  ASSERT_TRUE(update_snapshot(image, path("changed.pfm")).ok());
  Image brighter = image;
  for (auto& p : brighter.pixels) p = glm::vec4(glm::vec3(p) * 1.03f, p.w);
  SnapshotThresholds t;
  t.mean_de = 10.0;
  const std::vector<SnapshotOutcome> outcomes = {
      check_snapshot("same", image, path("same.pfm"), t),
      check_snapshot("changed", brighter, path("changed.pfm"), t),
      check_snapshot("missing", image, path("missing.pfm"), t),
  };
  EXPECT_EQ(snapshot_exit_code(outcomes), kExitImagesDiffer);
  EXPECT_EQ(snapshot_exit_code({outcomes[0]}), 0);
  SnapshotOutcome broken = outcomes[0];
  broken.error = "cannot write";
  EXPECT_EQ(snapshot_exit_code({outcomes[1], broken}), 1);

  const std::string text = snapshot_report_text(outcomes, t);
  EXPECT_EQ(text.rfind("1 of 3 images hold the thresholds (mean=0.5%,p99=2%,mean_de=10,p99_de=2,"
                       "alpha_mismatches=0)\n",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("  pass  same     mean 0%  p99 0%"), std::string::npos) << text;
  // 3% on every pixel but the PFM's four black corners: a mean of 2.97%.
  EXPECT_NE(text.find("  FAIL  changed  mean 2.97%  p99 3%"), std::string::npos) << text;
  EXPECT_NE(text.find("        mean relative luminance error 2.97% > 0.5%\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("        wrote " + path("changed.actual.pfm") + " and " +
                      path("changed.pfm.diff.png") + "\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  FAIL  missing  (" + path("missing.pfm") + ", radiance)\n"),
            std::string::npos)
      << text;

  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(snapshot_report_json(outcomes, t));
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["snapshots"], 3);
  EXPECT_EQ(j["failed"], 2);
  EXPECT_EQ(
      j["thresholds"],
      nlohmann::ordered_json::parse(
          R"({"mean": 0.005, "p99": 0.02, "mean_de": 10.0, "p99_de": 2.0, "alpha_mismatches": 0})"));
  ASSERT_EQ(j["results"].size(), 3u);
  const std::vector<std::string> keys = {"name",
                                         "passed",
                                         "golden",
                                         "actual",
                                         "diff",
                                         "compared",
                                         "golden_missing",
                                         "size_mismatch",
                                         "size",
                                         "golden_size",
                                         "pixels",
                                         "mean_relative_luminance_error",
                                         "p99_relative_luminance_error",
                                         "max_relative_luminance_error",
                                         "mean_delta_e2000",
                                         "p99_delta_e2000",
                                         "max_delta_e2000",
                                         "alpha_mismatches",
                                         "exposure",
                                         "golden_mean_luminance",
                                         "failures",
                                         "error"};
  for (const auto& r : j["results"]) {
    std::vector<std::string> have;
    for (const auto& [key, value] : r.items()) have.push_back(key);
    EXPECT_EQ(have, keys);
  }
  const auto& same_r = j["results"][0];
  EXPECT_EQ(same_r["name"], "same");
  EXPECT_EQ(same_r["passed"], true);
  EXPECT_EQ(same_r["golden"], path("same.pfm"));
  EXPECT_TRUE(same_r["actual"].is_null());
  EXPECT_TRUE(same_r["diff"].is_null());
  EXPECT_EQ(same_r["compared"], "radiance");
  EXPECT_EQ(same_r["size"], nlohmann::ordered_json::parse("[24, 16]"));
  EXPECT_EQ(same_r["pixels"], 24 * 16);
  EXPECT_EQ(same_r["failures"], nlohmann::ordered_json::array());
  EXPECT_TRUE(same_r["error"].is_null());
  const auto& changed_r = j["results"][1];
  EXPECT_EQ(changed_r["passed"], false);
  EXPECT_EQ(changed_r["actual"], path("changed.actual.pfm"));
  EXPECT_EQ(changed_r["diff"], path("changed.pfm.diff.png"));
  EXPECT_NEAR(changed_r["mean_relative_luminance_error"].get<double>(), 0.03 * 380 / 384, 1e-6);
  EXPECT_NEAR(changed_r["p99_relative_luminance_error"].get<double>(), 0.03, 1e-6);
  EXPECT_GT(changed_r["golden_mean_luminance"].get<double>(), 1000.0);
  EXPECT_GT(changed_r["exposure"].get<double>(), 0.0);
  EXPECT_EQ(changed_r["failures"].size(), 2u);
  const auto& missing_r = j["results"][2];
  EXPECT_EQ(missing_r["golden_missing"], true);
  EXPECT_EQ(missing_r["pixels"], 0);
  EXPECT_EQ(missing_r["golden_size"], nlohmann::ordered_json::parse("[0, 0]"));
}

// --- The defaults' derivation ---------------------------------------------------------

// Each channel of each pixel times (1 + amplitude * u), u uniform in [-1, 1].
Image with_noise(const Image& image, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Image out = image;
  for (auto& p : out.pixels) {
    for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(p[c] * (1.0 + amplitude * u(rng)));
  }
  return out;
}

TEST_F(SnapshotCheck, NoiseTenTimesTheGoldenTestsBoundPassesTheDefaults) {
  // The golden tests (tests/support/golden.h) allow 1e-3 relative on 99.5% of the
  // pixels between platforms; here every channel of every pixel moves by up to
  // 3e-3, which also rounds a few percent of the PNG's 8-bit values (and of the
  // HDR's shared-exponent mantissas) one step.
  const Image image = sky(64, 48);
  for (const char* name : {"n.pfm", "n.png", "n.exr", "n.hdr"}) {
    ASSERT_TRUE(update_snapshot(image, path(name)).ok());
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const SnapshotOutcome o = check_snapshot("n", with_noise(image, 3e-3, seed), path(name), {});
      EXPECT_TRUE(o.passed()) << name << " seed " << seed << "\n" << snapshot_report_text({o}, {});
      // The statistics stay well inside: 4x below the means.
      EXPECT_LT(o.difference.mean_relative_luminance_error, SnapshotThresholds{}.mean / 4);
      EXPECT_LT(o.difference.mean_delta_e2000, SnapshotThresholds{}.mean_de / 4);
    }
  }
}

TEST(SnapshotQuantisation, OneEightBitStepCostsWhatTheDocsSay) {
  // A colour of 8-bit codes and the colour with some of its channels one code
  // higher, as display-linear values: the relative luminance error (floor 1e-2,
  // as the check compares PNGs) and the CIEDE2000 of that step.
  // docs/snapshot_checks.md quotes the worst cases over all 2^24 colours: 6.2%
  // (near the floor), 1.7% where every channel is >= 128, 1.25 CIEDE2000 (the
  // green channel of a dark grey). Here: the grey axis, where the luminance and
  // the CIEDE2000 worst cases lie within 0.2% and 0.03, and a coarse grid.
  const double floor = atmosphere::CompareOptions{}.luminance_floor;
  const auto decode = [](int code) { return atmosphere::srgb_decode(code / 255.0); };
  const glm::dvec3 white = atmosphere::d65_white_xyz();
  const auto lab = [&](const glm::dvec3& rgb) {
    return atmosphere::xyz_to_lab(atmosphere::linear_srgb_to_xyz(rgb), white);
  };
  struct Worst {
    double rel = 0.0, rel_bright = 0.0, de = 0.0;
  };
  const auto step_from = [&](int r, int g, int b, Worst& w) {
    const int code[3] = {r, g, b};
    const glm::dvec3 c(decode(r), decode(g), decode(b));
    for (int mask = 1; mask < 8; ++mask) {
      glm::dvec3 s = c;
      for (int i = 0; i < 3; ++i) {
        if (mask & (1 << i)) s[i] = decode(code[i] + 1);
      }
      const double e = atmosphere::relative_luminance_error(s, c, floor);
      w.rel = std::max(w.rel, e);
      if (std::min({r, g, b}) >= 128) w.rel_bright = std::max(w.rel_bright, e);
      w.de = std::max(w.de, atmosphere::ciede2000(lab(c), lab(s)));
    }
  };
  Worst grey;
  for (int v = 0; v < 255; ++v) step_from(v, v, v, grey);
  EXPECT_NEAR(grey.rel, 0.061, 0.0005);
  EXPECT_NEAR(grey.rel_bright, 0.017, 0.0005);
  EXPECT_NEAR(grey.de, 1.225, 0.0005);
  Worst grid;
  for (int r = 0; r < 255; r += 6) {
    for (int g = 1; g < 255; g += 6) {
      for (int b = 2; b < 255; b += 6) step_from(r, g, b, grid);
    }
  }
  EXPECT_LE(grid.rel, 0.0625);
  EXPECT_LE(grid.rel_bright, 0.0171);
  EXPECT_LE(grid.de, 1.2465);
  // The p99 defaults hold one step everywhere but near the luminance floor.
  EXPECT_GT(SnapshotThresholds{}.p99, 0.0171);
  EXPECT_GT(SnapshotThresholds{}.p99_de, 1.2465);
}

}  // namespace
}  // namespace atmosphere_render
