// CIEDE2000 against the test pairs published with its definition (Sharma, Wu and
// Dalal, "The CIEDE2000 color-difference formula: implementation notes,
// supplementary test data, and mathematical observations", Color Research and
// Application 30(1), 2005, Table 1), and the image statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "atmosphere/colour.h"
#include "atmosphere/image_compare.h"

namespace atmosphere {
namespace {

struct Pair {
  glm::dvec3 lab1;
  glm::dvec3 lab2;
  double delta_e;
};

// The 34 pairs of Table 1 (L*, a*, b* of each sample and their Delta E00, given to
// four decimals).
const Pair kSharmaPairs[] = {
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

TEST(Ciede2000, MatchesSharmaTestData) {
  int index = 1;
  for (const Pair& pair : kSharmaPairs) {
    // The table rounds to 4 decimals: half a unit of the last place.
    EXPECT_NEAR(ciede2000(pair.lab1, pair.lab2), pair.delta_e, 0.5e-4) << "pair " << index;
    EXPECT_NEAR(ciede2000(pair.lab2, pair.lab1), pair.delta_e, 0.5e-4)
        << "pair " << index << " swapped";
    ++index;
  }
}

TEST(Ciede2000, ZeroForIdenticalColours) {
  EXPECT_EQ(ciede2000({50.0, 10.0, -20.0}, {50.0, 10.0, -20.0}), 0.0);
}

TEST(Lab, WhiteIsL100AndNeutral) {
  const glm::dvec3 lab = xyz_to_lab(d65_white_xyz(), d65_white_xyz());
  EXPECT_NEAR(lab.x, 100.0, 1e-9);
  EXPECT_NEAR(lab.y, 0.0, 1e-9);
  EXPECT_NEAR(lab.z, 0.0, 1e-9);
}

TEST(CompareImages, IdenticalImagesHaveNoError) {
  Image a(4, 2);
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    a.pixels[i] = glm::vec4(100.0f + static_cast<float>(i), 200.0f, 300.0f, 1.0f);
  }
  const ImageDifference d = compare_images(a, a);
  EXPECT_EQ(d.pixels, 8);
  EXPECT_EQ(d.mean_relative_luminance_error, 0.0);
  EXPECT_EQ(d.p99_delta_e2000, 0.0);
  EXPECT_EQ(d.alpha_mismatches, 0);
}

TEST(CompareImages, UniformScaleGivesThatRelativeError) {
  Image a(3, 3);
  for (auto& p : a.pixels) p = glm::vec4(1000.0f, 2000.0f, 3000.0f, 1.0f);
  Image b = a;
  for (auto& p : b.pixels) p = glm::vec4(glm::vec3(p) * 1.02f, 1.0f);
  const ImageDifference d = compare_images(b, a);
  EXPECT_NEAR(d.mean_relative_luminance_error, 0.02, 1e-6);
  EXPECT_NEAR(d.p99_relative_luminance_error, 0.02, 1e-6);
  EXPECT_GT(d.mean_delta_e2000, 0.0);
}

TEST(CompareImages, SkipsPixelsWithoutRaysAndCountsMismatches) {
  Image a(2, 1);
  a.pixels[0] = glm::vec4(10.0f, 10.0f, 10.0f, 1.0f);
  a.pixels[1] = glm::vec4(0.0f);
  Image b = a;
  b.pixels[1] = glm::vec4(5.0f, 5.0f, 5.0f, 1.0f);
  const ImageDifference d = compare_images(b, a);
  EXPECT_EQ(d.pixels, 1);
  EXPECT_EQ(d.alpha_mismatches, 1);
  EXPECT_EQ(d.max_relative_luminance_error, 0.0);
  // The other way round: the reference's ray pixel where the test has none is a
  // mismatch, not a colour error.
  const ImageDifference r = compare_images(a, b);
  EXPECT_EQ(r.pixels, 1);
  EXPECT_EQ(r.alpha_mismatches, 1);
  EXPECT_EQ(r.max_relative_luminance_error, 0.0);
  EXPECT_EQ(r.max_delta_e2000, 0.0);
}

TEST(CompareImages, DisplayValuesAreComparedAsTheyAre) {
  // Display values (a decoded PNG): the colour difference sees them without a
  // tone map, so it is the CIEDE2000 of the two colours' L*a*b* directly.
  Image a(1, 1);
  a.pixels[0] = glm::vec4(0.2f, 0.3f, 0.5f, 1.0f);
  Image b(1, 1);
  b.pixels[0] = glm::vec4(0.25f, 0.3f, 0.45f, 1.0f);
  CompareOptions display;
  display.display_values = true;
  const ImageDifference d = compare_images(b, a, display);
  const glm::dvec3 white = d65_white_xyz();
  const double expected = ciede2000(xyz_to_lab(linear_srgb_to_xyz(glm::dvec3(a.pixels[0])), white),
                                    xyz_to_lab(linear_srgb_to_xyz(glm::dvec3(b.pixels[0])), white));
  EXPECT_NEAR(d.max_delta_e2000, expected, 1e-9);
  EXPECT_EQ(d.exposure, 0.0);
  // As radiance the same numbers are tone-mapped first (at ln 2 / mean Y).
  const ImageDifference radiance = compare_images(b, a);
  const double e = std::log(2.0) / luminance_of_linear_srgb(glm::dvec3(a.pixels[0]));
  const auto mapped_lab = [&](const glm::vec4& p) {
    return xyz_to_lab(linear_srgb_to_xyz(tone_map(glm::dvec3(p), e)), white);
  };
  EXPECT_NEAR(radiance.exposure, e, 1e-9 * e);
  EXPECT_NEAR(radiance.max_delta_e2000, ciede2000(mapped_lab(a.pixels[0]), mapped_lab(b.pixels[0])),
              1e-9);
  EXPECT_GT(std::abs(radiance.max_delta_e2000 - expected), 0.05);
  EXPECT_NEAR(d.max_relative_luminance_error,
              relative_luminance_error(glm::dvec3(b.pixels[0]), glm::dvec3(a.pixels[0]), 1e-2),
              1e-12);
}

TEST(RelativeLuminanceError, UsesTheFloorAndFlagsNonFiniteValues) {
  EXPECT_NEAR(relative_luminance_error(glm::dvec3(1.1), glm::dvec3(1.0), 1e-2), 0.1, 1e-6);
  // Below the floor the difference is relative to the floor.
  EXPECT_NEAR(relative_luminance_error(glm::dvec3(0.002), glm::dvec3(0.001), 1e-2), 0.1, 1e-6);
  EXPECT_EQ(relative_luminance_error(glm::dvec3(NAN), glm::dvec3(1.0), 1e-2), 1e30);
}

TEST(Quantile, NearestRank) {
  EXPECT_EQ(quantile({}, 0.5), 0.0);
  EXPECT_EQ(quantile({3.0, 1.0, 2.0}, 0.0), 1.0);
  EXPECT_EQ(quantile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_EQ(quantile({3.0, 1.0, 2.0}, 1.0), 3.0);
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(i);
  EXPECT_EQ(quantile(hundred, 0.99), 99.0);
}

}  // namespace
}  // namespace atmosphere
