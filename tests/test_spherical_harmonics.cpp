// Spherical harmonics of bands 0-2: the basis is orthonormal (by a quadrature
// exact for its products), the clamped cosine's band factors give the closed-form
// irradiance of a point light, and project_environment_map() of an equirect or a
// cubemap image gives the closed forms of a uniform sky (E = pi L for every
// normal) and of a sky lit only above the horizon (E(up) = pi, E(down) = 0,
// E(horizon) = pi / 2, exactly, in the order-2 truncation) within a derived
// bound on its pixel quadrature.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/environment_map.h"
#include "atmosphere/spherical_harmonics.h"
#include "atmosphere/units.h"
#include "scattering_orders_tables.h"  // gauss_legendre

namespace atmosphere {
namespace {

// Products of two basis functions are polynomials of degree <= 4 in (x, y, z):
// 4 Gauss nodes in z (exact to degree 7) times 9 uniform azimuths (exact for
// trigonometric degree <= 8) integrate them exactly.
TEST(SphericalHarmonics, BasisIsOrthonormal) {
  std::vector<double> z, w;
  sos::gauss_legendre(4, -1.0, 1.0, z, w);
  double gram[kShCoefficientCount][kShCoefficientCount] = {};
  const int azimuths = 9;
  for (size_t i = 0; i < z.size(); ++i) {
    for (int j = 0; j < azimuths; ++j) {
      const double phi = 2.0 * kPi * j / azimuths;
      const double r = std::sqrt(1.0 - z[i] * z[i]);
      const auto y = sh_basis({r * std::cos(phi), r * std::sin(phi), z[i]});
      for (int a = 0; a < kShCoefficientCount; ++a) {
        for (int b = 0; b < kShCoefficientCount; ++b) {
          gram[a][b] +=
              y[static_cast<size_t>(a)] * y[static_cast<size_t>(b)] * w[i] * 2.0 * kPi / azimuths;
        }
      }
    }
  }
  for (int a = 0; a < kShCoefficientCount; ++a) {
    for (int b = 0; b < kShCoefficientCount; ++b) {
      EXPECT_NEAR(gram[a][b], a == b ? 1.0 : 0.0, 1e-12) << a << "," << b;
    }
  }
  // The documented constants and the order l (l + 1) + m (x, y, z picked out).
  const auto y = sh_basis(glm::normalize(glm::dvec3(1.0, 2.0, 3.0)));
  const glm::dvec3 d = glm::normalize(glm::dvec3(1.0, 2.0, 3.0));
  EXPECT_NEAR(y[0], 0.282095, 1e-6);
  EXPECT_NEAR(y[1], 0.488603 * d.y, 1e-6);
  EXPECT_NEAR(y[2], 0.488603 * d.z, 1e-6);
  EXPECT_NEAR(y[3], 0.488603 * d.x, 1e-6);
  EXPECT_NEAR(y[4], 1.092548 * d.x * d.y, 1e-6);
  EXPECT_NEAR(y[5], 1.092548 * d.y * d.z, 1e-6);
  EXPECT_NEAR(y[6], 0.315392 * (3.0 * d.z * d.z - 1.0), 1e-6);
  EXPECT_NEAR(y[7], 1.092548 * d.x * d.z, 1e-6);
  EXPECT_NEAR(y[8], 0.546274 * (d.x * d.x - d.y * d.y), 1e-6);
}

// A point light of power P from direction s has radiance coefficients P Y_k(s).
// Its exact irradiance is P max(0, n . s); the order-2 truncation is P sum_l A_l
// (2l + 1) / (4 pi) P_l(n . s): at n = s, P (1/4 + 1/2 + 5/16) = 1.0625 P; at n =
// -s, P (1/4 - 1/2 + 5/16) = 0.0625 P; at n . s = 0, P (1/4 - 5/32) = 0.09375 P.
TEST(SphericalHarmonics, PointLightIrradianceHasItsClosedForm) {
  const glm::dvec3 s = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  const glm::dvec3 power(2.0, 3.0, 5.0);
  ShProjection projection;
  projection.add(s, 1.0, power);  // a delta: the value times a unit "solid angle"
  EXPECT_EQ(projection.solid_angle_sr(), 1.0);
  const ShCoefficients irradiance = sh_irradiance_from_radiance(projection.coefficients());
  const glm::dvec3 side = glm::normalize(glm::cross(s, glm::dvec3(0.0, 0.0, 1.0)));
  const auto expect = [&](const glm::dvec3& n, double factor) {
    const glm::dvec3 e = evaluate_sh(irradiance, n);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e[c], factor * power[c], 1e-12);
  };
  expect(s, 1.0625);
  expect(-s, 0.0625);
  expect(side, 0.09375);
  EXPECT_EQ(sh_band(0), 0);
  EXPECT_EQ(sh_band(3), 1);
  EXPECT_EQ(sh_band(4), 2);
  EXPECT_EQ(sh_band(8), 2);
  EXPECT_DOUBLE_EQ(sh_cosine_factor(0), kPi);
  EXPECT_DOUBLE_EQ(sh_cosine_factor(1), 2.0 * kPi / 3.0);
  EXPECT_DOUBLE_EQ(sh_cosine_factor(2), kPi / 4.0);
}

// The largest |gradient| over the unit ball of each basis polynomial (a
// Lipschitz constant along chords): 0; c1 = 0.488603 for band 1; c2 = 1.092548
// for xy, yz, xz and x^2 - y^2 (2 c22 = c2); 6 c20 = 1.892352 for 3 z^2 - 1.
constexpr std::array<double, kShCoefficientCount> kGradientBound = {
    0.0, 0.488604, 0.488604, 0.488604, 1.092549, 1.092549, 1.892353, 1.092549, 1.092549};

// The largest distance from a pixel's centre direction to any direction in it:
// an equirect pixel is reached by at most half a row along a meridian then half
// a column along a parallel (arc <= (pi / H + 2 pi / W) / 2); a cube texel is a
// square of side 2 / N on a plane at distance >= 1, whose projection onto the
// sphere does not stretch distances (<= sqrt(2) / N).
double pixel_radius(const Camera& camera) {
  if (camera.model == CameraModel::kEquirect) {
    return 0.5 * (kPi / camera.height + 2.0 * kPi / camera.width);
  }
  return std::sqrt(2.0) / (camera.width / 4);
}

// The bound on each coefficient's quadrature error for an image that is constant
// over each pixel (as the tests' skies are): the coefficient is sum_i L_i
// integral over pixel i of Y_k, the projection takes Y_k at the centre, so the
// error is at most G_k * radius * sum_i |L_i| Omega_i.
std::array<double, kShCoefficientCount> coefficient_bounds(const Image& image,
                                                           const Camera& camera) {
  double weight = 0.0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4& p = image.at(x, y);
      if (p.a > 0.0f) {
        weight += std::max({std::fabs(p.r), std::fabs(p.g), std::fabs(p.b)}) *
                  *pixel_solid_angle(camera, x, y);
      }
    }
  }
  std::array<double, kShCoefficientCount> bounds{};
  for (int k = 0; k < kShCoefficientCount; ++k) {
    bounds[static_cast<size_t>(k)] =
        kGradientBound[static_cast<size_t>(k)] * pixel_radius(camera) * weight + 1e-12;
  }
  return bounds;
}

// The bound on E(n) from the coefficients' bounds.
double irradiance_bound(const std::array<double, kShCoefficientCount>& bounds,
                        const glm::dvec3& n) {
  const auto y = sh_basis(n);
  double sum = 0.0;
  for (int k = 0; k < kShCoefficientCount; ++k) {
    sum += sh_cosine_factor(sh_band(k)) * std::fabs(y[static_cast<size_t>(k)]) *
           bounds[static_cast<size_t>(k)];
  }
  return sum;
}

// An environment image of `camera` whose pixels hold radiance(world direction).
template <class F>
Image sky_image(const Camera& camera, F radiance) {
  Image image(camera.width, camera.height);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const auto d = view_direction(camera, x + 0.5, y + 0.5);
      image.at(x, y) = d ? glm::vec4(glm::vec3(radiance(*d)), 1.0f) : glm::vec4(0.0f);
    }
  }
  return image;
}

// Sizes at which the first-order bound above is about 1% of the coefficients
// (it falls as 1 / size; the projection takes milliseconds).
std::vector<Camera> environment_cameras() {
  Camera equirect;
  equirect.model = CameraModel::kEquirect;
  equirect.width = 1024;
  equirect.height = 512;
  Camera cubemap;
  cubemap.model = CameraModel::kCubemap;
  cubemap.width = 768;  // faces of 192 pixels: even, so the horizon runs between rows
  cubemap.height = 576;
  return {equirect, cubemap};
}

const std::vector<glm::dvec3>& test_normals() {
  static const std::vector<glm::dvec3> normals = {
      {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, glm::normalize(glm::dvec3(0.4, 0.7, -0.2))};
  return normals;
}

TEST(SphericalHarmonics, UniformSkyGivesPiTimesItsRadiance) {
  const glm::dvec3 radiance(1000.0, 2000.0, 4000.0);  // cd m^-2
  for (const Camera& camera : environment_cameras()) {
    const Image image = sky_image(camera, [&](const glm::dvec3&) { return radiance; });
    for (ShFrame frame : {ShFrame::kWorld, ShFrame::kCubeAxes}) {
      const Result<ShCoefficients> projected = project_environment_map(image, camera, frame);
      ASSERT_TRUE(projected.ok()) << projected.message();
      const ShCoefficients irradiance = sh_irradiance_from_radiance(*projected);
      const auto bounds = coefficient_bounds(image, camera);
      // Y00's integral is exact: the solid angles sum to 4 pi.
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR((*projected)[0][c], radiance[c] * 4.0 * kPi * 0.5 / std::sqrt(kPi),
                    1e-12 * radiance[c] * 4.0 * kPi);
      }
      for (const glm::dvec3& n : test_normals()) {
        const glm::dvec3 e = evaluate_sh(irradiance, n);
        const double bound = irradiance_bound(bounds, n);
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(e[c], kPi * radiance[c], bound * radiance[c] / radiance.b)
              << "camera " << static_cast<int>(camera.model) << " channel " << c;
        }
      }
    }
  }
}

// L = 1 above the horizon, 0 below: radiance coefficients L00 = 2 pi Y00 =
// sqrt(pi), L10 = c1 integral of z over the upper hemisphere = c1 pi, and 0 for
// the rest (L20's integral of 3 z^2 - 1 over z in [0, 1] is 0; the others are odd
// in azimuth). Irradiance: E(n) = pi L00 Y00 + (2 pi / 3) L10 c1 n_z = pi / 2 + (pi
// / 2) n_z: pi up, 0 down, pi / 2 on the horizon, as the exact integrals.
TEST(SphericalHarmonics, UpperHemisphereSkyHasItsClosedForm) {
  const double c1 = std::sqrt(3.0 / (4.0 * kPi));
  for (const Camera& camera : environment_cameras()) {
    const Image image =
        sky_image(camera, [](const glm::dvec3& d) { return glm::dvec3(d.z > 0.0 ? 1.0 : 0.0); });
    const auto bounds = coefficient_bounds(image, camera);
    for (ShFrame frame : {ShFrame::kWorld, ShFrame::kCubeAxes}) {
      const Result<ShCoefficients> projected = project_environment_map(image, camera, frame);
      ASSERT_TRUE(projected.ok()) << projected.message();
      // The zenith is z in the world frame, y in cube axes.
      const int up_index = frame == ShFrame::kWorld ? 2 : 1;
      for (int k = 0; k < kShCoefficientCount; ++k) {
        double want = 0.0;
        if (k == 0) want = std::sqrt(kPi);
        if (k == up_index) want = c1 * kPi;
        EXPECT_NEAR((*projected)[static_cast<size_t>(k)].g, want, bounds[static_cast<size_t>(k)])
            << "coefficient " << k << " camera " << static_cast<int>(camera.model);
      }
      const ShCoefficients irradiance = sh_irradiance_from_radiance(*projected);
      const auto in_frame = [&](const glm::dvec3& world) {
        return frame == ShFrame::kWorld ? world : world_to_cube_axes(world);
      };
      for (const glm::dvec3& n : test_normals()) {
        const double want = 0.5 * kPi + 0.5 * kPi * n.z;
        EXPECT_NEAR(evaluate_sh(irradiance, in_frame(n)).g, want, irradiance_bound(bounds, n))
            << "camera " << static_cast<int>(camera.model) << " normal " << n.x << "," << n.y << ","
            << n.z;
      }
      const double up = evaluate_sh(irradiance, in_frame({0, 0, 1})).g;
      std::printf("%s %dx%d: E(up) - pi = %.3g (bound %.3g)\n",
                  camera.model == CameraModel::kEquirect ? "equirect" : "cubemap", camera.width,
                  camera.height, up - kPi, irradiance_bound(bounds, {0, 0, 1}));
      EXPECT_NEAR(up, kPi, irradiance_bound(bounds, {0, 0, 1}));
      EXPECT_NEAR(evaluate_sh(irradiance, in_frame({0, 0, -1})).g, 0.0,
                  irradiance_bound(bounds, {0, 0, -1}));
    }
  }
}

// The bound above is first order in the pixel size, which keeps it simple and
// safe; the projection (centre values over exact solid angles, a midpoint rule)
// is second order: halving the pixel size divides the error of E(up) for the
// upper-hemisphere sky by 4 asymptotically (by more than 3 here). A wrong solid
// angle or direction would leave a first-order (or constant) error.
TEST(SphericalHarmonics, ErrorsFallAsTheSquareOfThePixelSize) {
  for (Camera camera : environment_cameras()) {
    camera.width /= 4;  // equirect 256x128 and 512x256; cubemap 192x144 and 384x288
    camera.height /= 4;
    double errors[2] = {};
    for (double& error : errors) {
      const Image image =
          sky_image(camera, [](const glm::dvec3& d) { return glm::dvec3(d.z > 0.0 ? 1.0 : 0.0); });
      const Result<ShCoefficients> projected =
          project_environment_map(image, camera, ShFrame::kWorld);
      ASSERT_TRUE(projected.ok()) << projected.message();
      error = std::fabs(evaluate_sh(sh_irradiance_from_radiance(*projected), {0, 0, 1}).g - kPi);
      camera.width *= 2;
      camera.height *= 2;
    }
    std::printf("%s: E(up) error %.3g, then %.3g at twice the size (ratio %.2f)\n",
                camera.model == CameraModel::kEquirect ? "equirect" : "cubemap", errors[0],
                errors[1], errors[0] / errors[1]);
    EXPECT_GT(errors[0] / errors[1], 3.0);
    EXPECT_LT(errors[0] / errors[1], 5.0);
  }
}

TEST(SphericalHarmonics, ProjectionRejectsWhatIsNotASphere) {
  Camera fisheye;
  fisheye.width = fisheye.height = 8;
  const Result<ShCoefficients> bad = project_environment_map(Image(8, 8), fisheye, ShFrame::kWorld);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("equirect or cubemap"), std::string::npos) << bad.message();
  Camera equirect;
  equirect.model = CameraModel::kEquirect;
  equirect.width = 16;
  equirect.height = 8;
  const Result<ShCoefficients> size =
      project_environment_map(Image(8, 8), equirect, ShFrame::kWorld);
  ASSERT_FALSE(size.ok());
  EXPECT_NE(size.message().find("does not match"), std::string::npos) << size.message();
  Camera cube;
  cube.model = CameraModel::kCubemap;
  cube.width = 10;
  cube.height = 7;
  const Result<ShCoefficients> cross = project_environment_map(Image(10, 7), cube, ShFrame::kWorld);
  ASSERT_FALSE(cross.ok());
  EXPECT_NE(cross.message().find("4N x 3N"), std::string::npos) << cross.message();
}

}  // namespace
}  // namespace atmosphere
