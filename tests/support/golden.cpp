#include "support/golden.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "atmosphere/image_io.h"

namespace atmosphere::testing {

bool regenerate_goldens() {
  const char* env = std::getenv("ATMOSPHERE_REGENERATE_GOLDENS");
  return env != nullptr && std::string(env) == "1";
}

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

void expect_matches_golden(const std::string& golden_dir, const std::string& output_dir,
                           const std::string& name, const Image& actual, double exposure,
                           const GoldenTolerance& tolerance) {
  const std::string base = golden_dir + "/" + name;
  if (regenerate_goldens()) {
    ASSERT_TRUE(write_pfm(base + ".pfm", actual).ok());
    ASSERT_TRUE(write_png(base + ".png", actual, exposure).ok());
    std::printf("regenerated %s.{pfm,png}\n", base.c_str());
    return;
  }
  Result<Image> expected = read_pfm(base + ".pfm");
  ASSERT_TRUE(expected.ok()) << expected.message()
                             << "\n(run tests/regenerate_goldens.sh to create the goldens)";
  Result<Srgb8Image> expected_png = read_png(base + ".png", 4);
  ASSERT_TRUE(expected_png.ok()) << expected_png.message();
  ASSERT_EQ(expected->width, actual.width);
  ASSERT_EQ(expected->height, actual.height);
  ASSERT_EQ(expected_png->width, actual.width);
  ASSERT_EQ(expected_png->height, actual.height);

  // PFM has no alpha: compare colour only, treating alpha-0 pixels as black.
  Image diff(actual.width, actual.height);
  int failing = 0;
  int over_hard_limit = 0;
  double worst = 0.0;
  const double hard = tolerance.hard_limit / tolerance.relative;  // in units of the tolerance
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const glm::vec4 a = actual.at(x, y).w > 0.0f ? actual.at(x, y) : glm::vec4(0.0f);
      const glm::vec4 e = expected->at(x, y);
      double pixel = 0.0;  // the worst channel's error in units of the tolerance
      for (int c = 0; c < 3; ++c) {
        const double allowed = tolerance.relative * std::abs(e[c]) + tolerance.absolute;
        pixel = std::max(pixel, std::abs(a[c] - e[c]) / allowed);
      }
      worst = std::max(worst, pixel * tolerance.relative);
      if (pixel > 1.0) ++failing;
      if (pixel > hard) ++over_hard_limit;
      const float shade = pixel > 1.0 ? 1.0f : static_cast<float>(0.5 * pixel);
      diff.at(x, y) = glm::vec4(shade, shade, shade, 1.0f);
    }
  }
  const int pixels = actual.width * actual.height;
  const Srgb8Image actual_png = encode_srgb8(actual, exposure, 4);
  int png_off = 0;
  for (size_t i = 0; i < actual_png.pixels.size(); ++i) {
    if (std::abs(int(actual_png.pixels[i]) - int(expected_png->pixels[i])) > 1) ++png_off;
  }
  const int allowed_failing = static_cast<int>(tolerance.failing_fraction * pixels);
  const bool ok =
      failing <= allowed_failing && over_hard_limit <= tolerance.hard_limit_pixels && png_off == 0;
  EXPECT_LE(failing, allowed_failing)
      << name << ": pixels beyond " << number(tolerance.relative) << " relative";
  EXPECT_LE(over_hard_limit, tolerance.hard_limit_pixels)
      << name << ": pixels beyond " << number(tolerance.hard_limit) << " relative";
  EXPECT_EQ(png_off, 0) << name << ": PNG channels more than 1/255 off";
  std::printf("%-24s %d/%d pixels beyond %s (worst %.2e relative), PNG channels off: %d\n",
              name.c_str(), failing, pixels, number(tolerance.relative).c_str(), worst, png_off);
  if (!ok) {
    const std::string dir = output_dir + "/golden";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::string out = dir + "/" + name;
    EXPECT_TRUE(write_pfm(out + ".actual.pfm", actual).ok());
    EXPECT_TRUE(write_png(out + ".actual.png", actual, exposure).ok());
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

}  // namespace atmosphere::testing
