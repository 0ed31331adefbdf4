// The shared shader maths (shaders/atmosphere_functions.glsl compiled as C++, in
// float) against the double-precision physics layer. Tolerances follow from float
// rounding: kEps = 2^-24 is the unit roundoff, and each bound names the terms
// whose rounding it covers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "atmosphere/colour.h"
#include "atmosphere/geometry.h"
#include "atmosphere/optical_depth.h"
#include "atmosphere/params.h"
#include "atmosphere/phase.h"
#include "atmosphere/profile.h"
#include "atmosphere/renderer.h"
#include "atmosphere/units.h"
#include "support/shader_test_functions.h"
#include "transmittance_table.h"

namespace atmosphere {
namespace {

namespace sh = atmosphere::shader;

constexpr double kEps = 0x1p-24;
constexpr double kBottom = 6360e3;
constexpr double kTop = 6420e3;

sh::AtmosphereParameters earth(int width = 512, int height = 128) {
  return make_atmosphere_parameters(earth_preset(), 1, width, height);
}

// Radii from the ground to the top, including the float neighbours of the ground.
std::vector<float> test_radii() {
  const float b = static_cast<float>(kBottom);
  return {b,
          std::nextafter(b, 1e9f),
          b + 1.0f,
          b + 10.0f,
          b + 1000.0f,
          b + 8000.0f,
          b + 30e3f,
          static_cast<float>(kTop) - 1.0f,
          static_cast<float>(kTop)};
}

// Zenith cosines: a uniform grid, plus the horizon and its neighbourhood.
std::vector<float> test_cosines(float r) {
  std::vector<float> mu;
  for (int i = 0; i <= 40; ++i) mu.push_back(-1.0f + 0.05f * static_cast<float>(i));
  const double rho = std::sqrt((r - kBottom) * (r + kBottom));
  const double mu_h = -rho / r;
  for (double e : {0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    mu.push_back(static_cast<float>(mu_h + e));
    mu.push_back(static_cast<float>(mu_h - e));
  }
  mu.push_back(0.0f);
  return mu;
}

// The float discriminant D = (r mu)^2 + c errs by about 4 kEps ((r mu)^2 + |c|);
// a root -r mu +- sqrt(D) then errs by that over 2 sqrt(D) (or sqrt of it, at a
// tangent), plus the rounding of the root itself and of r mu.
double root_tolerance(double r, double mu, double c, double d_exact, double D) {
  const double dD = 4.0 * kEps * (r * mu * r * mu + std::abs(c));
  const double sqrt_error = D > dD ? dD / (2.0 * std::sqrt(D)) : std::sqrt(dD);
  return 8.0 * kEps * (d_exact + r * std::abs(mu)) + sqrt_error + 1e-6;
}

TEST(ShaderFunctions, DistanceToTopMatchesDoublePrecision) {
  const sh::AtmosphereParameters a = earth();
  for (float r : test_radii()) {
    for (float mu : test_cosines(r)) {
      const double rd = r;
      const double mud = mu;
      const double expected = distance_to_top(rd, mud, kTop);
      const double D = rd * mud * rd * mud + (kTop - rd) * (kTop + rd);
      const double tol = root_tolerance(rd, mud, (kTop - rd) * (kTop + rd), expected, D);
      EXPECT_NEAR(sh::distance_to_top_atmosphere_boundary(a, r, mu), expected, tol)
          << "r " << r << " mu " << mu;
    }
  }
}

TEST(ShaderFunctions, GroundIntersectionMatchesDoublePrecision) {
  const sh::AtmosphereParameters a = earth();
  int compared = 0;
  for (float r : test_radii()) {
    for (float mu : test_cosines(r)) {
      const double rd = r;
      const double mud = mu;
      const double c = (rd - kBottom) * (rd + kBottom);
      const double D = rd * mud * rd * mud - c;
      const bool expected = ray_meets_ground(rd, mud, kBottom);
      // Within float rounding of the tangent, either answer is right.
      if (std::abs(D) <= 8.0 * kEps * (rd * mud * rd * mud + c) && mu < 0.0f) continue;
      ASSERT_EQ(sh::ray_intersects_ground(a, r, mu), expected) << "r " << r << " mu " << mu;
      if (!expected) continue;
      const double d = distance_to_ground(rd, mud, kBottom);
      EXPECT_NEAR(sh::distance_to_bottom_atmosphere_boundary(a, r, mu), d,
                  root_tolerance(rd, mud, c, d, D))
          << "r " << r << " mu " << mu;
      ++compared;
    }
  }
  EXPECT_GT(compared, 50);
}

TEST(ShaderFunctions, SlightlyAboveTheGround) {
  const sh::AtmosphereParameters a = earth();
  const float b = a.bottom_radius;
  const float r = std::nextafter(b, 1e9f);  // 0.5 m up: the first float above
  // Straight down: the ground is r - b away, exactly.
  EXPECT_FLOAT_EQ(sh::distance_to_bottom_atmosphere_boundary(a, r, -1.0f), r - b);
  EXPECT_TRUE(sh::ray_intersects_ground(a, r, -1.0f));
  // Horizontal: misses the ground, reaches the top after sqrt(top^2 - r^2).
  EXPECT_FALSE(sh::ray_intersects_ground(a, r, 0.0f));
  const double expected = std::sqrt((kTop - r) * (kTop + static_cast<double>(r)));
  EXPECT_NEAR(sh::distance_to_top_atmosphere_boundary(a, r, 0.0f), expected, 4.0 * kEps * expected);
  // On the ground, the horizon ray is tangent: it does not meet the ground.
  EXPECT_FALSE(sh::ray_intersects_ground(a, b, 0.0f));
  EXPECT_TRUE(sh::ray_intersects_ground(a, b, -1e-6f));
  EXPECT_EQ(sh::distance_to_bottom_atmosphere_boundary(a, b, -0.5f), 0.0f);
}

TEST(ShaderFunctions, RadiusAndCosineAlongTheRay) {
  for (float r : test_radii()) {
    for (float mu : {-1.0f, -0.3f, -0.01f, 0.0f, 0.2f, 1.0f}) {
      for (float d : {0.0f, 1.0f, 1000.0f, 50e3f, 300e3f}) {
        const double expected = radius_at(r, mu, d);
        // The final rounding of r_d (kEps r_d) plus float relative error of the
        // correction term (about 4 kEps of it).
        const double correction = std::abs(expected - r);
        const float r_d = sh::radius_at_distance(r, mu, d);
        EXPECT_NEAR(r_d, expected, kEps * expected + 4.0 * kEps * correction + 1e-6)
            << "r " << r << " mu " << mu << " d " << d;
        EXPECT_NEAR(sh::cosine_at_distance(r, mu, 1.0f, d, r_d), mu_at(r, mu, d), 1e-6);
      }
    }
  }
}

TEST(ShaderFunctions, MoveToTopBoundary) {
  const sh::AtmosphereParameters a = earth();
  // From 100 km above the top looking straight down: moved by 100 km.
  float r = a.top_radius + 100e3f;
  float mu = -1.0f;
  float offset = -1.0f;
  EXPECT_TRUE(sh::move_to_top_atmosphere_boundary(a, r, mu, offset));
  EXPECT_FLOAT_EQ(r, a.top_radius);
  EXPECT_FLOAT_EQ(mu, -1.0f);
  EXPECT_NEAR(offset, 100e3f, 0.1f);
  // Looking up or past the atmosphere: no change.
  r = a.top_radius + 100e3f;
  mu = 0.5f;
  EXPECT_FALSE(sh::move_to_top_atmosphere_boundary(a, r, mu, offset));
  EXPECT_EQ(offset, 0.0f);
  mu = -0.1f;  // passes ~ r sqrt(1 - 0.01) = 6.49e6 m from the centre: misses
  EXPECT_FALSE(sh::move_to_top_atmosphere_boundary(a, r, mu, offset));
  // A slanted ray against the double-precision intersection.
  const double r0 = kTop + 100e3;
  const double mu0 = -0.3;
  r = static_cast<float>(r0);
  mu = static_cast<float>(mu0);
  ASSERT_TRUE(sh::move_to_top_atmosphere_boundary(a, r, mu, offset));
  const auto hit = intersect_sphere(r0, mu0, kTop);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(offset, hit->near_m, 1e-5 * hit->near_m);
  EXPECT_NEAR(mu, mu_at(r0, mu0, hit->near_m), 1e-5);
  // Inside: nothing moves.
  r = a.bottom_radius + 1000.0f;
  EXPECT_TRUE(sh::move_to_top_atmosphere_boundary(a, r, mu, offset));
  EXPECT_EQ(offset, 0.0f);
}

TEST(ShaderFunctions, ProfileDensityMatchesDoublePrecision) {
  const sh::AtmosphereParameters a = earth();
  const AtmosphereParams p = earth_preset();
  for (double h : {-10.0, 0.0, 1.0, 500.0, 1200.0, 8000.0, 10e3, 24e3, 25e3, 26e3, 40e3, 60e3}) {
    const sh::vec3 rho = sh::get_densities(a, static_cast<float>(h));
    EXPECT_NEAR(rho.x, density(p.rayleigh->density, h), 4e-7) << h;
    EXPECT_NEAR(rho.y, density(p.mie->density, h), 4e-7) << h;
    EXPECT_NEAR(rho.z, density(p.ozone->density, h), 4e-7) << h;
  }
  sh::DensityProfile constant{2, 1.0f, 0.0f, 1.0f};
  EXPECT_EQ(sh::get_profile_density(constant, 12345.0f), 1.0f);
}

// 2 pi * integral_{-1}^{1} p(nu) dnu by Simpson's rule in double on 2000
// intervals (its error, h^4/180 max|p''''|, is below 1e-7 for |g| <= 0.8 at this
// step); the float function's own rounding is ~1e-7 relative.
template <class F>
double integrate_over_sphere(F phase) {
  const int n = 20000;
  const double h = 2.0 / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += w * static_cast<double>(phase(static_cast<float>(-1.0 + i * h)));
  }
  return 2.0 * kPi * sum * h / 3.0;
}

TEST(ShaderFunctions, PhaseFunctionsIntegrateToOne) {
  EXPECT_NEAR(integrate_over_sphere([](float) { return sh::isotropic_phase_function(); }), 1.0,
              1e-6);
  EXPECT_NEAR(integrate_over_sphere([](float nu) { return sh::rayleigh_phase_function(nu); }), 1.0,
              1e-6);
  for (float g : {-0.5f, 0.0f, 0.3f, 0.8f}) {
    EXPECT_NEAR(integrate_over_sphere(
                    [g](float nu) { return sh::henyey_greenstein_phase_function(g, nu); }),
                1.0, 1e-5)
        << g;
    EXPECT_NEAR(
        integrate_over_sphere([g](float nu) { return sh::cornette_shanks_phase_function(g, nu); }),
        1.0, 1e-5)
        << g;
  }
}

TEST(ShaderFunctions, PhaseFunctionsMatchDoublePrecision) {
  sh::AtmosphereParameters a = earth();
  for (float nu : {-1.0f, -0.5f, 0.0f, 0.5f, 0.9f, 0.999f, 1.0f}) {
    EXPECT_NEAR(sh::rayleigh_phase_function(nu), rayleigh_phase(nu), 1e-6 * rayleigh_phase(nu));
    for (float g : {-0.3f, 0.0f, 0.8f}) {
      const double hg = henyey_greenstein_phase(g, nu);
      const double cs = cornette_shanks_phase(g, nu);
      // HG near nu = 1 with g = 0.8 divides by (1 - g)^3: 1e-5 relative covers
      // the float rounding of 1 + g^2 - 2 g nu.
      EXPECT_NEAR(sh::henyey_greenstein_phase_function(g, nu), hg, 1e-5 * hg);
      EXPECT_NEAR(sh::cornette_shanks_phase_function(g, nu), cs, 1e-5 * cs);
    }
  }
  a.mie_g = 0.8f;
  a.mie_phase_model = 0;
  EXPECT_NEAR(sh::mie_phase_function(a, 0.3f), henyey_greenstein_phase(0.8f, 0.3f), 1e-6);
  a.mie_phase_model = 1;
  EXPECT_NEAR(sh::mie_phase_function(a, 0.3f), cornette_shanks_phase(0.8f, 0.3f), 1e-6);
}

TEST(ShaderFunctions, TextureCoordinatesPutTheEdgesOnTexelCentres) {
  const sh::AtmosphereParameters a = earth(512, 128);
  // Zenith at the top of the atmosphere: u at texel 0's centre, v at the last.
  sh::vec2 uv = sh::get_transmittance_texture_uv_from_r_mu(a, a.top_radius, 1.0f);
  EXPECT_NEAR(uv.x, 0.5f / 512.0f, 1e-7f);
  EXPECT_NEAR(uv.y, 1.0f - 0.5f / 128.0f, 1e-7f);
  // The horizon from the ground: the last u texel centre, v texel 0's centre.
  uv = sh::get_transmittance_texture_uv_from_r_mu(a, a.bottom_radius, 0.0f);
  EXPECT_NEAR(uv.x, 1.0f - 0.5f / 512.0f, 1e-6f);
  EXPECT_NEAR(uv.y, 0.5f / 128.0f, 1e-7f);
}

TEST(ShaderFunctions, MappingRoundTripUvToRMuToUv) {
  const sh::AtmosphereParameters a = earth(512, 128);
  const double big_h = std::sqrt((kTop - kBottom) * (kTop + kBottom));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  double worst_ratio = 0.0;
  for (int k = 0; k < 20000; ++k) {
    // Between the outer texel centres, where the mapping is defined.
    const sh::vec2 uv(0.5f / 512.0f + unit(rng) * (1.0f - 1.0f / 512.0f),
                      0.5f / 128.0f + unit(rng) * (1.0f - 1.0f / 128.0f));
    float r = 0.0f;
    float mu = 0.0f;
    sh::get_r_mu_from_transmittance_texture_uv(a, uv, r, mu);
    ASSERT_GE(r, a.bottom_radius);
    ASSERT_LE(r, a.top_radius);
    // The table holds rays that do not meet the ground; the inverse may land a
    // rounding error below the horizon, never further. Next to the ground that
    // error is the rounding of r (0.25 m of altitude h), which moves the
    // horizon's cosine -sqrt(2 h / r) by up to sqrt(2 * 0.25 / r) = 2.8e-4.
    if (sh::ray_intersects_ground(a, r, mu)) {
      const float mu_h = -sh::get_horizon_distance(a, r) / r;
      ASSERT_NEAR(mu, mu_h, 3e-4f) << "r " << r;
    }
    if (r - a.bottom_radius < 1.0f) continue;  // rho is not defined by r below ~1 m
    const sh::vec2 back = sh::get_transmittance_texture_uv_from_r_mu(a, r, mu);
    // The round trip is limited by the rounding of r to a float (dr = 0.25 m),
    // which moves rho = sqrt(r^2 - bottom^2) by dr r / rho: v by that over H, and
    // x_mu (through d_max = rho + H) by that over d_max - d_min; u = 1 -
    // sqrt(1 - x_mu) magnifies a change of x_mu by 1 / (2 sqrt(1 - x_mu)) next to
    // the horizon. The lookups see the same rounded r; the table error test
    // measures what it does to T. Tolerances: those terms plus 0.01 texel.
    const double rho = std::sqrt((r - kBottom) * (r + kBottom));
    const double drho = 0.25 * r / rho + 0.1;
    const double span = rho + big_h - (kTop - r);
    const double x_u = (uv.x - 0.5 / 512.0) / (1.0 - 1.0 / 512.0);
    // x_mu also carries float rounding of d against d_max - d_min (~4 kEps d); a
    // factor 2 covers the rounding of the intermediate steps (mu, d, rho).
    const double dx_mu = 2.0 * (drho / span + 4.0 * kEps * (rho + big_h) / span);
    const double tol_u = 0.01 + 512.0 * dx_mu / (2.0 * std::max(1.0 - x_u, 1e-6));
    const double tol_v = 0.01 + 128.0 * drho / big_h;
    const double eu = std::abs(back.x - uv.x) * 512.0;
    const double ev = std::abs(back.y - uv.y) * 128.0;
    worst_ratio = std::max({worst_ratio, eu / tol_u, ev / tol_v});
    EXPECT_LE(eu, tol_u) << "uv " << uv.x << " " << uv.y << " h " << r - a.bottom_radius;
    EXPECT_LE(ev, tol_v) << "uv " << uv.x << " " << uv.y << " h " << r - a.bottom_radius;
  }
  std::printf("uv -> (r, mu) -> uv: worst error / tolerance %.3f\n", worst_ratio);
}

TEST(ShaderFunctions, MappingRoundTripRMuToUvToRMu) {
  const sh::AtmosphereParameters a = earth(512, 128);
  for (float r : test_radii()) {
    // At the top every upward ray has d = 0 (T = 1): mu is not recoverable there,
    // and need not be. Just below it, d ~ (top - r) / mu is tiny and mu is poorly
    // determined by it, again where T ~ 1.
    if (r > a.top_radius - 1000.0f) continue;
    const double rho = std::sqrt((r - kBottom) * (r + kBottom));
    for (double x : {0.0, 0.1, 0.5, 0.9, 0.99, 0.999, 1.0}) {
      // Directions from the zenith down to the horizon, mu_h + x (1 - mu_h).
      const double mu_h = -rho / r;
      const float mu = static_cast<float>(1.0 - x * (1.0 - mu_h));
      const sh::vec2 uv = sh::get_transmittance_texture_uv_from_r_mu(a, r, mu);
      float r2 = 0.0f;
      float mu2 = 0.0f;
      sh::get_r_mu_from_transmittance_texture_uv(a, uv, r2, mu2);
      EXPECT_NEAR(r2, r, 2.0) << "r " << r << " mu " << mu;
      EXPECT_NEAR(mu2, mu, 2e-4) << "r " << r << " mu " << mu;
    }
  }
}

// A 3 x 2 texture with 2 layers whose texel (i, j, layer) holds i + 10 j + 100 layer.
struct SmallTexture {
  std::vector<float> data;
  sh::sampler2DArray sampler;
  SmallTexture() {
    for (int layer = 0; layer < 2; ++layer)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i)
          for (int c = 0; c < 4; ++c)
            data.push_back(static_cast<float>(i + 10 * j + 100 * layer + c));
    sampler = {data.data(), 3, 2, 2};
  }
};

TEST(ShaderFunctions, SamplerEmulatesLinearClampToEdge) {
  SmallTexture t;
  // Texel centres give the texels.
  EXPECT_EQ(sh::texture(t.sampler, sh::vec3(0.5f / 3.0f, 0.25f, 0.0f)).x, 0.0f);
  EXPECT_EQ(sh::texture(t.sampler, sh::vec3(2.5f / 3.0f, 0.75f, 1.0f)).x, 112.0f);
  EXPECT_EQ(sh::texture(t.sampler, sh::vec3(2.5f / 3.0f, 0.75f, 1.0f)).w, 115.0f);
  // Halfway between centres: the mean, bilinearly.
  EXPECT_NEAR(sh::texture(t.sampler, sh::vec3(1.0f / 3.0f, 0.5f, 0.0f)).x, 5.5f, 1e-5f);
  // Outside the outer centres: clamped to the edge texels.
  EXPECT_EQ(sh::texture(t.sampler, sh::vec3(-1.0f, -1.0f, 0.0f)).x, 0.0f);
  EXPECT_EQ(sh::texture(t.sampler, sh::vec3(0.99f, 0.99f, 0.0f)).x, 12.0f);
  // The layer is rounded to the nearest and clamped.
  EXPECT_EQ(sh::texture(t.sampler, sh::vec3(0.5f / 3.0f, 0.25f, 0.6f)).x, 100.0f);
  EXPECT_EQ(sh::texture(t.sampler, sh::vec3(0.5f / 3.0f, 0.25f, 7.0f)).x, 100.0f);
  EXPECT_EQ(sh::texture(t.sampler, sh::vec3(0.5f / 3.0f, 0.25f, -3.0f)).x, 0.0f);
}

TEST(ShaderFunctions, SunVisibleFraction) {
  const sh::AtmosphereParameters a = earth();
  for (float r : {a.bottom_radius, a.bottom_radius + 10e3f, a.top_radius}) {
    const float rho = sh::get_horizon_distance(a, r);
    const float cos_h = -rho / r;
    const float sin_h = a.bottom_radius / r;
    const float alpha = a.sun_angular_radius;
    EXPECT_NEAR(sh::get_sun_visible_fraction(a, r, cos_h), 0.5f, 1e-3f);
    EXPECT_EQ(sh::get_sun_visible_fraction(a, r, cos_h + 1.01f * sin_h * alpha), 1.0f);
    EXPECT_EQ(sh::get_sun_visible_fraction(a, r, cos_h - 1.01f * sin_h * alpha), 0.0f);
    EXPECT_EQ(sh::get_sun_visible_fraction(a, r, 1.0f), 1.0f);
  }
}

TEST(ShaderFunctions, ColumnDensityMatchesDoublePrecisionQuadrature) {
  const sh::AtmosphereParameters a = earth();
  const AtmosphereParams p = earth_preset();
  for (float r : {a.bottom_radius, a.bottom_radius + 1000.0f, a.bottom_radius + 30e3f}) {
    const double rho = std::sqrt((r - kBottom) * (r + kBottom));
    for (double mu : {1.0, 0.5, 0.1, 0.0, -rho / r + 1e-4, -rho / r}) {
      const float muf = static_cast<float>(mu);
      if (sh::ray_intersects_ground(a, r, muf)) continue;
      const ColumnDensity expected = column_density_to_boundary(p, r, muf, 8192);
      const sh::vec3 c =
          sh::compute_column_density_to_top_atmosphere_boundary(a, r, muf, kDefaultPathSamples);
      // Trapezoid error with 512 intervals per part, plus float rounding of the
      // altitudes (0.25 m of a float radius against H = 1.2 km): 2e-4 relative.
      EXPECT_NEAR(c.x, expected.rayleigh_m, 2e-4 * expected.rayleigh_m) << r << " " << mu;
      EXPECT_NEAR(c.y, expected.mie_m, 2e-4 * expected.mie_m) << r << " " << mu;
      EXPECT_NEAR(c.z, expected.ozone_m, 2e-4 * expected.ozone_m + 1e-3) << r << " " << mu;
    }
  }
}

// The table lookups and the single-scattering march on a real table.
struct TableFixture {
  sh::AtmosphereUniforms uniforms;
  sh::AtmosphereParameters atmosphere;
  sh::AtmosphereBand band;
  TransmittanceTable table;
  sh::sampler2DArray sampler;
  TableFixture() {
    table = build_transmittance_table(earth_preset(), rgb_wavelengths_nm()).value();
    uniforms = make_atmosphere_uniforms(earth_preset(), rgb_wavelengths_nm(),
                                        spectrum_to_xyz_weights(rgb_wavelengths_nm()), table.width,
                                        table.height);
    atmosphere = uniforms.atmosphere;
    band = uniforms.bands[0];
    sampler = {table.data.data(), table.width, table.height, table.layers};
  }
};

// A view block with `view_samples` intervals along each view ray.
sh::ViewParameters march_view(int view_samples) {
  sh::ViewParameters v{};
  v.view_samples = view_samples;
  v.shadow_samples = 16;
  return v;
}

TEST(ShaderFunctions, TransmittanceIsMultiplicativeAlongARay) {
  const TableFixture f;
  for (float mu : {0.8f, 0.05f, -0.2f}) {
    const float r = f.atmosphere.bottom_radius + 2000.0f;
    const bool ground = sh::ray_intersects_ground(f.atmosphere, r, mu);
    const float d = 0.5f * sh::distance_to_nearest_atmosphere_boundary(f.atmosphere, r, mu, ground);
    const float d1 = 0.4f * d;
    const float r1 = sh::radius_at_distance(r, mu, d1);
    const float mu1 = sh::cosine_at_distance(r, mu, 1.0f, d1, r1);
    const sh::vec4 whole = sh::get_transmittance(f.atmosphere, f.sampler, 0, r, mu, d, ground);
    const sh::vec4 parts =
        sh::get_transmittance(f.atmosphere, f.sampler, 0, r, mu, d1, ground) *
        sh::get_transmittance(f.atmosphere, f.sampler, 0, r1, mu1, d - d1, ground);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(parts[c], whole[c], 2e-3 * whole[c]) << mu << " " << c;
  }
}

TEST(ShaderFunctions, SingleScatteringWithTableMatchesShadowMarch) {
  const TableFixture f;
  const float r = f.atmosphere.bottom_radius + 100.0f;
  for (float mu : {0.9f, 0.3f, 0.02f}) {
    for (float mu_s : {0.7f, 0.1f}) {
      const float nu = mu * mu_s + std::sqrt((1.0f - mu * mu) * (1.0f - mu_s * mu_s));
      const float length = sh::distance_to_top_atmosphere_boundary(f.atmosphere, r, mu);
      sh::vec4 rt, mt, rs, ms;
      sh::compute_single_scattering(f.atmosphere, f.band, f.sampler, 0, r, mu, mu_s, nu, length, 64,
                                    false, 0, rt, mt);
      sh::compute_single_scattering(f.atmosphere, f.band, f.sampler, 0, r, mu, mu_s, nu, length, 64,
                                    true, 256, rs, ms);
      for (int c = 0; c < 3; ++c) {
        EXPECT_GT(rt[c], 0.0f);
        // The sun is well above the horizon at every sample, so the table's
        // transmittance (max error ~1e-3) and the marched one agree to that.
        EXPECT_NEAR(rt[c], rs[c], 2e-3f * rs[c]) << mu << " " << mu_s << " " << c;
        EXPECT_NEAR(mt[c], ms[c], 2e-3f * ms[c]) << mu << " " << mu_s << " " << c;
      }
      EXPECT_EQ(rt[3], 0.0f);  // the unused lane
    }
  }
}

// The march's nodes: increasing, from 0 through every cut (the perigee and the
// shadow's edges, each on a node) to the end of the ray, for rays with the
// perigee behind, inside and beyond the ray, with and without a shadow (inside
// the ray, from its start, to its end, around the perigee or beside it); every
// piece gets at least one segment, and the march has `segments` in all where
// they suffice.
TEST(ShaderFunctions, ViewMarchNodesCrowdAroundThePerigeeAndTheShadow) {
  const float length = 400e3f;
  const sh::vec2 shadows[] = {{0.0f, 0.0f},     {50e3f, 120e3f}, {0.0f, 80e3f},
                              {300e3f, length}, {0.0f, length},  {140e3f, 260e3f}};
  for (float t_p : {0.0f, 1e3f, 150e3f, 400e3f}) {
    for (const sh::vec2 shadow : shadows) {
      for (int segments : {1, 2, 8}) {
        const int n = 4;
        sh::vec4 ends;
        sh::ivec4 last;
        sh::get_view_march_pieces(t_p, shadow, length, segments, n, ends, last);
        const auto node = [&](int i) {
          return sh::get_view_march_node_distance(t_p, shadow, ends, last, n, i);
        };
        std::vector<float> cuts = {t_p};
        if (shadow.x < shadow.y) cuts.insert(cuts.end(), {shadow.x, shadow.y});
        int pieces = 0;
        float start = 0.0f;
        for (int k = 0; k < 4; ++k) {
          EXPECT_GE(ends[k], start);
          EXPECT_EQ((last[k] - (k > 0 ? last[k - 1] : 0)) % n, 0);
          pieces += ends[k] > start ? 1 : 0;
          start = ends[k];
        }
        // At least one segment per piece; `segments` in all when they suffice.
        EXPECT_EQ(last.w, std::max(segments, std::max(pieces, 1)) * n)
            << t_p << " " << shadow.x << " " << segments;
        EXPECT_EQ(node(0), 0.0f);
        EXPECT_NEAR(node(last.w), length, 0.1f);
        for (int k = 0; k < 3; ++k) {
          const float cut = node(last[k]);
          EXPECT_NEAR(cut, ends[k], 0.1f);
          if (ends[k] > 0.0f && ends[k] < length) {
            EXPECT_TRUE(std::find(cuts.begin(), cuts.end(), ends[k]) != cuts.end());
          }
        }
        float previous = -1.0f;
        for (int i = 0; i <= last.w; ++i) {
          const float t = node(i);
          EXPECT_GT(t, previous) << t_p << " " << shadow.x << " " << segments << " " << i;
          previous = t;
        }
      }
    }
  }
  // With a shadow the segments go by the square root of the pieces' lengths:
  // perigee behind, sunlit [0, 16 km], shadow [16, 216 km], sunlit [216, 932
  // km]: one each, and of the other 5 (shares 0.44, 1.57, 2.98, rounded by
  // largest remainder to 0, 2, 3) two more to the shadow and three more to the
  // long sunlit piece.
  sh::vec4 ends;
  sh::ivec4 last;
  sh::get_view_march_pieces(0.0f, sh::vec2(16e3f, 216e3f), 932e3f, 8, 4, ends, last);
  EXPECT_EQ(ends, sh::vec4(0.0f, 16e3f, 216e3f, 932e3f));
  EXPECT_EQ(last, sh::ivec4(0, 4, 16, 32));
  // Without one, the near and far parts get half each, whatever their lengths.
  sh::get_view_march_pieces(2e3f, sh::vec2(0.0f), 932e3f, 8, 4, ends, last);
  EXPECT_EQ(last, sh::ivec4(16, 16, 16, 32));
}

// The sky pass's one march (column densities accumulated along the ray for the
// view transmittance) against the direct form (table transmittance between the
// points) with 32x the nodes, and its transmittance along the whole ray against
// the double-precision column densities: up, grazing, into the ground from 100 m
// and 10 km, and through the limb into the ground from the top of the atmosphere.
TEST(ShaderFunctions, MarchedSingleScatteringMatchesTheDirectForm) {
  const TableFixture f;
  const float bottom = f.atmosphere.bottom_radius;
  const float top = f.atmosphere.top_radius;
  const struct {
    float r, mu;
  } rays[] = {{bottom + 100.0f, 0.9f},   {bottom + 100.0f, 0.3f}, {bottom + 100.0f, 0.02f},
              {bottom + 100.0f, -0.05f}, {bottom + 10e3f, -0.3f}, {top, -0.15f}};
  double worst_scattering = 0.0;
  double worst_transmittance = 0.0;
  for (const auto& ray : rays) {
    for (float mu_s : {0.7f, 0.1f}) {
      const float nu = ray.mu * mu_s + std::sqrt((1.0f - ray.mu * ray.mu) * (1.0f - mu_s * mu_s));
      const bool ground = sh::ray_intersects_ground(f.atmosphere, ray.r, ray.mu);
      const float length =
          sh::distance_to_nearest_atmosphere_boundary(f.atmosphere, ray.r, ray.mu, ground);
      sh::vec4 rd, md, lm, tm;
      sh::compute_single_scattering(f.atmosphere, f.band, f.sampler, 0, ray.r, ray.mu, mu_s, nu,
                                    length, 1024, false, 0, rd, md);
      sh::compute_single_scattering_marched(sh::lane_uniforms(f.uniforms), march_view(32),
                                            f.sampler, ray.r, ray.r - bottom, ray.mu, mu_s, nu,
                                            length, lm, tm);
      const sh::vec4 ld = rd + md;
      const ColumnDensity exact = column_density_to_boundary(earth_preset(), ray.r, ray.mu, 8192);
      for (int c = 0; c < 3; ++c) {
        const double el = std::abs(lm[c] - ld[c]) / ld[c];
        const double td = std::exp(-(f.band.rayleigh_scattering[c] * exact.rayleigh_m +
                                     f.band.mie_extinction[c] * exact.mie_m +
                                     f.band.ozone_absorption[c] * exact.ozone_m));
        const double et = std::abs(tm[c] - td) / td;
        // The table's own error (1e-3 in T) in the direct form and the march's
        // quadrature with 8 x 4 intervals (measured worst: 3.0e-3 in scattering,
        // 3.0e-3 in T on the limb ray into the ground, tau ~ 5 there).
        EXPECT_LT(el, 5e-3) << ray.r - bottom << " " << ray.mu << " " << mu_s << " " << c;
        EXPECT_LT(et, 5e-3) << ray.r - bottom << " " << ray.mu << " " << c;
        worst_scattering = std::max(worst_scattering, el);
        worst_transmittance = std::max(worst_transmittance, et);
      }
      EXPECT_EQ(lm[3], 0.0f);
    }
  }
  std::printf("marched vs direct: worst relative difference %.2e (scattering), %.2e (T)\n",
              worst_scattering, worst_transmittance);
}

TEST(ShaderFunctions, GroundAndSunDisk) {
  const TableFixture f;
  const float r = f.atmosphere.bottom_radius + 1000.0f;
  // Looking up: no ground; looking down: albedo / pi * E * T * mu_s * T_view.
  EXPECT_EQ(sh::compute_ground_radiance(f.atmosphere, f.band, f.sampler, 0, r, 0.5f, 0.5f, 0.5f),
            sh::vec4(0.0f));
  const sh::vec4 ground =
      sh::compute_ground_radiance(f.atmosphere, f.band, f.sampler, 0, r, -1.0f, 1.0f, -1.0f);
  const sh::vec4 sun_at_ground = sh::get_transmittance_to_top_atmosphere_boundary(
      f.atmosphere, f.sampler, 0, f.atmosphere.bottom_radius, 1.0f);
  const sh::vec4 view = sh::get_transmittance(f.atmosphere, f.sampler, 0, r, -1.0f, 1000.0f, true);
  for (int c = 0; c < 3; ++c) {
    const float expected = f.band.ground_albedo[c] / static_cast<float>(kPi) *
                           f.band.solar_irradiance[c] * sun_at_ground[c] * view[c];
    EXPECT_NEAR(ground[c], expected, 1e-5f * expected);
  }
  // The sun disk: E / (2 pi (1 - cos alpha)) * T inside the disk (the reference's
  // radiance, here in double), nothing outside.
  const float alpha = f.atmosphere.sun_angular_radius;
  const sh::vec4 disk =
      sh::compute_sun_disk_radiance(f.atmosphere, f.band, f.sampler, 0, r, 0.5f, 1.0f);
  const sh::vec4 t =
      sh::get_transmittance_to_top_atmosphere_boundary(f.atmosphere, f.sampler, 0, r, 0.5f);
  for (int c = 0; c < 3; ++c) {
    const float expected =
        static_cast<float>(f.band.solar_irradiance[c] /
                           (2.0 * kPi * (1.0 - std::cos(static_cast<double>(alpha)))) * t[c]);
    EXPECT_NEAR(disk[c], expected, 1e-5f * expected);
  }
  EXPECT_EQ(sh::compute_sun_disk_radiance(f.atmosphere, f.band, f.sampler, 0, r, 0.5f,
                                          std::cos(2.0f * alpha)),
            sh::vec4(0.0f));
}

}  // namespace
}  // namespace atmosphere
