// The cubemap camera sees the sky the equirect camera sees: the reference
// integrator renders both (8 wavelengths, few quadrature nodes: the same
// integrator on both sides, so only the directions differ), and every cube texel
// agrees with the equirect map sampled bilinearly at the texel's direction,
// within the bilinear interpolation's error bound. With the sun placed on one
// texel's centre, that texel alone sees the sun disk.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/environment_map.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/spectrum.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

// The cube's faces are 24 pixels; the sun sits on the centre of texel (17, 7) of
// face +X (off the face's axes of symmetry, so that a flipped or turned face
// moves it): cube direction (1, 0.375, -0.458), elevation 18.4 and azimuth 24.6
// degrees.
constexpr int kFace = 24;
constexpr int kSunFace = 0;
constexpr int kSunTexelS = 17;
constexpr int kSunTexelT = 7;

SkyView view_of(CameraModel model, int width, int height) {
  SkyView view;
  view.camera.model = model;
  view.camera.width = width;
  view.camera.height = height;
  view.altitude_m = 500.0;
  const glm::dvec3 sun =
      cube_direction(kSunFace, (kSunTexelS + 0.5) / kFace, (kSunTexelT + 0.5) / kFace);
  view.sun_elevation_rad = std::asin(sun.z);
  view.sun_azimuth_rad = std::atan2(sun.y, sun.x);
  return view;
}

struct Renders {
  SkyView equirect_view = view_of(CameraModel::kEquirect, 256, 128);
  SkyView cube_view = view_of(CameraModel::kCubemap, 4 * kFace, 3 * kFace);
  // Without the sun disk (an edge bilinear interpolation cannot follow), and
  // the cube map once more with it.
  Image equirect;
  Image cube;
  Image cube_with_sun;
};

const Renders& renders() {
  static const Renders r = [] {
    Renders out;
    ReferenceOptions options;
    options.wavelengths_nm = uniform_wavelengths(8);
    options.view_samples = 48;
    options.shadow_samples = 24;
    options.threads = 2;
    out.cube_with_sun = ReferenceIntegrator(earth_preset(), options).render(out.cube_view);
    options.sun_disk = false;
    const ReferenceIntegrator reference(earth_preset(), options);
    out.equirect = reference.render(out.equirect_view);
    out.cube = reference.render(out.cube_view);
    return out;
  }();
  return r;
}

// The equirect image's value at fractional pixel coordinates (fx, fy) measured
// from the first pixel's centre, bilinear, wrapping in azimuth.
glm::dvec3 texel(const Image& image, int x, int y) {
  const int w = image.width;
  const glm::vec4& p = image.at(((x % w) + w) % w, y);
  return {p.r, p.g, p.b};
}

TEST(CubemapVsEquirect, CubeTexelsAgreeWithTheEquirectMap) {
  const Renders& r = renders();
  const Image& eq = r.equirect;
  const int w = eq.width;
  const int h = eq.height;
  const double yaw = r.equirect_view.camera.yaw_rad;
  int compared = 0;
  int tight = 0;  // comparisons whose bound is below 1% of the value
  double worst = 0.0;
  for (int y = 0; y < r.cube.height; ++y) {
    for (int x = 0; x < r.cube.width; ++x) {
      const auto d = view_direction(r.cube_view.camera, x + 0.5, y + 0.5);
      ASSERT_EQ(d.has_value(), r.cube.at(x, y).a > 0.0f) << x << "," << y;
      if (!d) continue;
      // The direction's place in the equirect image (camera.h's mapping inverted).
      const double azimuth = std::atan2(d->y, d->x);
      const double elevation = std::asin(std::clamp(d->z, -1.0, 1.0));
      double px = (yaw + kPi - azimuth) * w / (2.0 * kPi);
      const double py = (0.5 * kPi - elevation) * h / kPi;
      // Bilinear interpolation needs a row centre above and below: skip the
      // polar caps beyond the outermost row centres (0.2% of the sphere).
      if (py < 0.5 || py > h - 0.5) continue;
      px -= 0.5;
      const double fy = py - 0.5;
      const int i0 = static_cast<int>(std::floor(px));
      const int j0 = static_cast<int>(std::floor(fy));
      // Nor near the horizon, the edge between the ground and the sky (rows h / 2
      // - 1 and h / 2 lie on either side of it): neither the interpolation (rows
      // j0, j0 + 1) nor the curvature estimate below (rows j0 - 2 .. j0 + 3) may
      // reach across it.
      if (j0 - 2 <= h / 2 - 1 && j0 + 3 >= h / 2) continue;
      const double a = px - i0;
      const double b = fy - j0;
      const glm::dvec3 sampled =
          (1 - b) * ((1 - a) * texel(eq, i0, j0) + a * texel(eq, i0 + 1, j0)) +
          b * ((1 - a) * texel(eq, i0, j0 + 1) + a * texel(eq, i0 + 1, j0 + 1));
      // The bilinear error bound, (hx^2 / 8) max|f_xx| + (hy^2 / 8) max|f_yy|
      // over the cell, with h^2 f'' estimated by the second differences at the
      // cell's nodes and their neighbours (rows j0 - 1 .. j0 + 2, clamped). The
      // differences sample the curvature rather than bound it: the factor 2 is a
      // guard on that estimate.
      constexpr double kCurvatureGuard = 2.0;
      glm::dvec3 dxx(0.0), dyy(0.0);
      for (int j = std::max(j0 - 1, 1); j <= std::min(j0 + 2, h - 2); ++j) {
        for (int i = i0 - 1; i <= i0 + 2; ++i) {
          dxx = glm::max(
              dxx, glm::abs(texel(eq, i + 1, j) - 2.0 * texel(eq, i, j) + texel(eq, i - 1, j)));
          dyy = glm::max(
              dyy, glm::abs(texel(eq, i, j + 1) - 2.0 * texel(eq, i, j) + texel(eq, i, j - 1)));
        }
      }
      const glm::vec4& c = r.cube.at(x, y);
      const glm::dvec3 cube(c.r, c.g, c.b);
      for (int k = 0; k < 3; ++k) {
        // Float storage of both images: 2^-24 relative each.
        const double bound =
            kCurvatureGuard * (dxx[k] + dyy[k]) / 8.0 + 2.0 * 6.0e-8 * std::fabs(cube[k]);
        const double error = std::fabs(cube[k] - sampled[k]);
        EXPECT_LE(error, bound) << "cube pixel " << x << "," << y << " channel " << k << ": cube "
                                << cube[k] << ", equirect " << sampled[k];
        worst = std::max(worst, bound > 0.0 ? error / bound : 0.0);
        tight += bound < 0.01 * std::fabs(cube[k]) ? 1 : 0;
      }
      ++compared;
    }
  }
  std::printf(
      "compared %d cube texels; %.1f%% of the channel comparisons within 1%%; worst "
      "error / bound %.3f\n",
      compared, 100.0 * tight / (3.0 * compared), worst);
  // Every texel with a ray but the polar caps' and the horizon band's (6 of 128
  // rows: 7.4% of the sphere), and most of them tightly.
  EXPECT_GT(compared, 6 * kFace * kFace * 90 / 100);
  EXPECT_GT(tight, 3 * compared * 8 / 10);
}

// The sun disk (0.27 degrees in radius) is much smaller than a texel (4.8
// degrees at a face's centre): only the texel whose centre ray points at the sun
// sees it, and then it outshines every other texel by orders of magnitude.
TEST(CubemapVsEquirect, OnlyTheSunsTexelSeesTheSun) {
  const Renders& r = renders();
  const CubeTexel texel = cube_texel_of(sun_direction(r.cube_view));
  EXPECT_EQ(texel.face, kSunFace);
  EXPECT_EQ(static_cast<int>(texel.s * kFace), kSunTexelS);
  EXPECT_EQ(static_cast<int>(texel.t * kFace), kSunTexelT);
  const glm::ivec2 cell = cross_cell(kSunFace);
  const int sun_x = cell.x * kFace + kSunTexelS;
  const int sun_y = cell.y * kFace + kSunTexelT;
  float brightest_other = 0.0f;
  for (int y = 0; y < r.cube_with_sun.height; ++y) {
    for (int x = 0; x < r.cube_with_sun.width; ++x) {
      if (x == sun_x && y == sun_y) continue;
      brightest_other = std::max(brightest_other, r.cube_with_sun.at(x, y).g);
      // Elsewhere the disk changes nothing.
      EXPECT_EQ(r.cube_with_sun.at(x, y), r.cube.at(x, y)) << x << "," << y;
    }
  }
  // The disk's luminance is about 1e9 cd m^-2 at this elevation, the sky's 1e4.
  EXPECT_GT(r.cube_with_sun.at(sun_x, sun_y).g, 1000.0f * brightest_other);
}

}  // namespace
}  // namespace atmosphere
