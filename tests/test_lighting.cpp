// Sun and sky light (lighting.h): closed-form cases, the sun's transmittance
// against the reference integrator's, the sky's irradiance against the
// reference's single scattering, the spherical harmonics' band-limit bound,
// the cost, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <vector>

#include "atmosphere/camera.h"
#include "atmosphere/colour.h"
#include "atmosphere/lighting.h"
#include "atmosphere/optical_depth.h"
#include "atmosphere/reference.h"
#include "atmosphere/units.h"
#include "scattering_orders_tables.h"  // gauss_legendre

namespace atmosphere {
namespace {

const glm::dvec3 kZenith(0.0, 0.0, 1.0);

glm::dvec3 sun_at(double elevation_deg) {
  return direction_from_angles(radians(elevation_deg), radians(30.0));
}

// The solar spectrum's colour at `wavelengths_nm`, lux: what the sun gives
// outside any atmosphere.
glm::dvec3 solar_colour(const AtmosphereParams& params, const std::vector<double>& wavelengths_nm) {
  const SampledAtmosphere s = sample_atmosphere(params, wavelengths_nm);
  return xyz_to_linear_srgb(
      spectrum_to_xyz(spectrum_to_xyz_weights(wavelengths_nm), s.solar_irradiance));
}

// Float rounding of the shaders' colour weights and sums (relative).
constexpr double kFloatRelative = 1e-5;

void expect_near_rel(const glm::dvec3& actual, const glm::dvec3& expected, double rel,
                     const char* what) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], rel * std::abs(expected[c])) << what << ", channel " << c;
  }
}

TEST(SunLight, NoAtmosphereGivesTheSolarIrradianceTimesTheCosine) {
  const AtmosphereParams empty;  // no media
  SunLightOptions o;
  o.wavelengths_nm = uniform_wavelengths(16);
  const glm::dvec3 solar = solar_colour(empty, o.wavelengths_nm);
  for (double elevation : {90.0, 60.0, 20.0}) {
    const Result<SunLight> light = sun_light(empty, 1000.0, sun_at(elevation), o);
    ASSERT_TRUE(light.ok()) << light.message();
    expect_near_rel(light->illuminance_lux, solar, kFloatRelative, "normal");
    expect_near_rel(light->horizontal_illuminance_lux, solar * std::sin(radians(elevation)),
                    kFloatRelative, "horizontal");
    EXPECT_EQ(light->visible_fraction, 1.0);
  }
  // The disk's radiance is the irradiance over its solid angle.
  const Result<SunLight> light = sun_light(empty, 0.0, kZenith, o);
  const double half = 0.5 * empty.sun_angular_radius_rad;
  const double solid_angle = 4.0 * kPi * std::sin(half) * std::sin(half);
  expect_near_rel(light->disk_radiance * solid_angle, solar, kFloatRelative, "disk");
}

TEST(SunLight, PlanetShadowAndTheHorizon) {
  const AtmosphereParams earth = earth_preset();
  // Below the horizon at the ground: none.
  const Result<SunLight> below = sun_light(earth, 0.0, sun_at(-0.5));
  ASSERT_TRUE(below.ok()) << below.message();
  EXPECT_EQ(below->visible_fraction, 0.0);
  EXPECT_EQ(below->illuminance_lux, glm::dvec3(0.0));
  // At the ground with the sun's centre on the horizon, half the disk shows.
  const Result<SunLight> half = sun_light(earth, 0.0, sun_at(0.0));
  EXPECT_NEAR(half->visible_fraction, 0.5, 1e-3);
  EXPECT_GT(half->illuminance_lux.x, 0.0);
  // From 10 km the horizon is 3.2 deg below the horizontal: the sun at -1 deg
  // still shines, reddened (red > blue).
  const Result<SunLight> high = sun_light(earth, 10e3, sun_at(-1.0));
  EXPECT_EQ(high->visible_fraction, 1.0);
  EXPECT_GT(high->illuminance_lux.x, high->illuminance_lux.z);
  EXPECT_EQ(high->horizontal_illuminance_lux, glm::dvec3(0.0));
  // Earth at noon: of the order of 100 000 lux, less than outside the air.
  const Result<SunLight> noon = sun_light(earth, 0.0, kZenith);
  const double lux = luminance_of_linear_srgb(noon->illuminance_lux);
  std::printf("earth, sun at the zenith, ground: %.0f lux (top of the atmosphere %.0f lux)\n", lux,
              luminance_of_linear_srgb(solar_colour(earth, SunLightOptions{}.wavelengths_nm)));
  EXPECT_GT(lux, 80e3);
  EXPECT_LT(lux, luminance_of_linear_srgb(solar_colour(earth, SunLightOptions{}.wavelengths_nm)));
}

// Against the reference integrator: the sun ray's spectral transmittance (its
// own double-precision march), times the solar spectrum, through the
// reference's colour weights. The bound is the transmittance table's (1e-3
// relative in T where T > 1e-4, quality.h): this quadrature is the table's
// texel quadrature without the table's interpolation, so it must meet it.
TEST(SunLight, MatchesTheReferenceTransmittance) {
  constexpr double kBound = 1e-3;
  double worst = 0.0;
  for (const AtmosphereParams& params : {earth_preset(), earth_hazy_preset()}) {
    SunLightOptions o;
    o.wavelengths_nm = uniform_wavelengths(16);
    ReferenceOptions ro;
    ro.wavelengths_nm = o.wavelengths_nm;
    ro.view_samples = 2048;
    const ReferenceIntegrator reference(params, ro);
    const SampledAtmosphere sampled = sample_atmosphere(params, o.wavelengths_nm);
    for (double altitude : {0.0, 2000.0, 30e3}) {
      for (double elevation : {90.0, 30.0, 8.0, 3.0}) {
        const glm::dvec3 s = sun_at(elevation);
        const RayResult ray = reference.trace({0.0, 0.0, params.bottom_radius_m + altitude}, s, s);
        std::vector<double> irradiance(ray.transmittance.size());
        double t_min = 1.0;
        for (size_t i = 0; i < irradiance.size(); ++i) {
          irradiance[i] = sampled.solar_irradiance[i] * ray.transmittance[i];
          t_min = std::min(t_min, ray.transmittance[i]);
        }
        if (t_min < 1e-4) continue;
        const glm::dvec3 expected =
            xyz_to_linear_srgb(spectrum_to_xyz(reference.xyz_weights(), irradiance));
        const Result<SunLight> light = sun_light(params, altitude, s, o);
        ASSERT_TRUE(light.ok()) << light.message();
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(light->illuminance_lux[c], expected[c], kBound * expected[c])
              << "altitude " << altitude << " m, sun " << elevation << " deg, channel " << c;
          worst = std::max(worst, std::abs(light->illuminance_lux[c] / expected[c] - 1.0));
        }
      }
    }
  }
  std::printf("sun_light against the reference: worst relative error %.2e (bound %.0e)\n", worst,
              kBound);
}

TEST(SunLight, Cost) {
  const AtmosphereParams earth = earth_preset();
  constexpr int kCalls = 200;
  const auto begin = std::chrono::steady_clock::now();
  double sum = 0.0;
  for (int i = 0; i < kCalls; ++i) {
    sum += sun_light(earth, 100.0, sun_at(10.0 + 0.1 * i))->illuminance_lux.y;
  }
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count() /
      kCalls;
  std::printf("sun_light: %.1f us per call (48 wavelengths, 250 samples)\n", us);
  EXPECT_GT(sum, 0.0);
  EXPECT_LT(us, 2000.0);  // regression guard: 150 us measured on a busy shared 2-core machine
}

TEST(SunLight, RejectsBadInput) {
  const AtmosphereParams earth = earth_preset();
  const auto message = [&](double altitude, glm::dvec3 sun, SunLightOptions o = {}) {
    const Result<SunLight> r = sun_light(earth, altitude, sun, o);
    EXPECT_FALSE(r.ok());
    return r.ok() ? std::string() : r.message();
  };
  EXPECT_NE(message(-1.0, kZenith).find("altitude_m"), std::string::npos);
  EXPECT_NE(message(70e3, kZenith).find("altitude_m"), std::string::npos);
  EXPECT_NE(message(0.0, glm::dvec3(0.0)).find("sun_direction"), std::string::npos);
  EXPECT_NE(message(0.0, glm::dvec3(NAN, 0.0, 1.0)).find("sun_direction"), std::string::npos);
  SunLightOptions bad;
  bad.wavelengths_nm = {300.0};
  EXPECT_NE(message(0.0, kZenith, bad).find("wavelengths_nm"), std::string::npos);
  bad.wavelengths_nm = {500.0, 500.0};
  EXPECT_NE(message(0.0, kZenith, bad).find("distinct"), std::string::npos);
  AtmosphereParams invalid = earth;
  invalid.top_radius_m = invalid.bottom_radius_m;
  EXPECT_FALSE(sun_light(invalid, 0.0, kZenith).ok());
}

SkyLightOptions fast_sky(bool multiple_scattering) {
  SkyLightOptions o;
  o.wavelengths_nm = uniform_wavelengths(8);
  o.multiple_scattering = multiple_scattering;
  return o;
}

TEST(SkyLight, NoAtmosphereHasNoSky) {
  const Result<SkyLight> sky = SkyLight::create(AtmosphereParams{}, fast_sky(true));
  ASSERT_TRUE(sky.ok()) << sky.message();
  const Result<SkyIrradiance> e = sky->irradiance(0.0, sun_at(40.0));
  ASSERT_TRUE(e.ok()) << e.message();
  EXPECT_EQ(e->horizontal_lux, glm::dvec3(0.0));
}

// The horizontal irradiance against the reference's single scattering, by the
// same quadrature of the same directions, so only the march differs. The
// bound: the sky pass's target for the mean relative error of its march
// against the reference (1 %, README "Real time": measured 0.16 %); an
// irradiance is a weighted mean of the rays' radiances.
TEST(SkyLight, SingleScatteringMatchesTheReference) {
  constexpr double kBound = 0.01;
  const AtmosphereParams earth = earth_preset();
  const SkyLightOptions o = fast_sky(false);
  const Result<SkyLight> sky = SkyLight::create(earth, o);
  ASSERT_TRUE(sky.ok()) << sky.message();
  ReferenceOptions ro;
  ro.wavelengths_nm = o.wavelengths_nm;
  ro.view_samples = 96;
  ro.shadow_samples = 48;
  ro.sun_disk = false;
  const ReferenceIntegrator reference(earth, ro);
  std::vector<double> mus, mu_w;
  sos::gauss_legendre(o.zenith_nodes, 0.0, 1.0, mus, mu_w);
  for (double altitude : {0.0, 5000.0}) {
    for (double elevation : {60.0, 10.0}) {
      const glm::dvec3 sun = direction_from_angles(radians(elevation), 0.0);
      glm::dvec3 expected(0.0);
      for (size_t i = 0; i < mus.size(); ++i) {
        const double sin_mu = std::sqrt(1.0 - mus[i] * mus[i]);
        for (int j = 0; j < o.azimuth_nodes; ++j) {
          const double phi = (j + 0.5) * kPi / o.azimuth_nodes;
          const glm::dvec3 d(sin_mu * std::cos(phi), sin_mu * std::sin(phi), mus[i]);
          const RayResult ray =
              reference.trace({0.0, 0.0, earth.bottom_radius_m + altitude}, d, sun);
          const glm::dvec3 radiance =
              xyz_to_linear_srgb(spectrum_to_xyz(reference.xyz_weights(), ray.radiance));
          expected += radiance * (2.0 * mus[i] * mu_w[i] * kPi / o.azimuth_nodes);
        }
      }
      const Result<SkyIrradiance> e = sky->irradiance(altitude, sun);
      ASSERT_TRUE(e.ok()) << e.message();
      std::printf("altitude %5.0f m, sun %2.0f deg: horizontal %8.1f lux, reference %8.1f lux\n",
                  altitude, elevation, luminance_of_linear_srgb(e->horizontal_lux),
                  luminance_of_linear_srgb(expected));
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e->horizontal_lux[c], expected[c], kBound * expected[c])
            << "altitude " << altitude << " m, sun " << elevation << " deg, channel " << c;
      }
    }
  }
}

// The 9 coefficients' irradiance differs from the quadrature's own for any
// normal n by the clamped cosine's band limit: E(n) - E_2(n) = sum of L w
// (max(0, t) - c_2(t)), t = n . w, with c_2(t) = 1/4 + t/2 + 5/32 (3 t^2 - 1)
// (Funk-Hecke, A_l of sh_cosine_factor), so |E - E_2| <= max|max(0, t) -
// c_2(t)| integral L = (3/32) integral L, and integral L = c_0 / Y_00.
TEST(SkyLight, ShIrradianceWithinTheBandLimitBound) {
  const Result<SkyLight> sky = SkyLight::create(earth_preset(), fast_sky(true));
  ASSERT_TRUE(sky.ok()) << sky.message();
  for (double elevation : {45.0, 5.0}) {
    const glm::dvec3 sun = sun_at(elevation);
    const Result<SkyIrradiance> e = sky->irradiance(0.0, sun);
    ASSERT_TRUE(e.ok()) << e.message();
    const glm::dvec3 total = e->radiance_sh[0] / 0.28209479177387814;
    const glm::dvec3 up = evaluate_sh(e->irradiance_sh, kZenith);
    for (int c = 0; c < 3; ++c) {
      EXPECT_LE(std::abs(up[c] - e->horizontal_lux[c]), 3.0 / 32.0 * total[c] * (1.0 + 1e-9));
    }
    std::printf(
        "sun %2.0f deg: horizontal %.1f lux, SH +z %.1f lux, SH toward the sun %.1f lux, "
        "SH down %.1f lux\n",
        elevation, luminance_of_linear_srgb(e->horizontal_lux), luminance_of_linear_srgb(up),
        luminance_of_linear_srgb(evaluate_sh(e->irradiance_sh, sun)),
        luminance_of_linear_srgb(evaluate_sh(e->irradiance_sh, -kZenith)));
    // The sky is brighter toward the sun than away from it. (Below, the sunlit
    // ground of albedo 0.1 can outshine the sky above: rho (E_sun + E_sky).)
    const glm::dvec3 away(-sun.x, -sun.y, sun.z);
    EXPECT_GT(luminance_of_linear_srgb(evaluate_sh(e->irradiance_sh, glm::normalize(sun))),
              luminance_of_linear_srgb(evaluate_sh(e->irradiance_sh, glm::normalize(away))));
  }
}

// Multiple scattering adds light, the more the lower the sun; the quadrature
// converges (regression guard at the measured change from doubling the nodes).
TEST(SkyLight, MultipleScatteringShareAndConvergence) {
  const AtmosphereParams earth = earth_preset();
  const Result<SkyLight> single = SkyLight::create(earth, fast_sky(false));
  const Result<SkyLight> multiple = SkyLight::create(earth, fast_sky(true));
  SkyLightOptions fine = fast_sky(true);
  fine.zenith_nodes *= 2;
  fine.azimuth_nodes *= 2;
  fine.view_samples *= 2;
  const Result<SkyLight> finer = SkyLight::create(earth, fine);
  ASSERT_TRUE(single.ok() && multiple.ok() && finer.ok());
  for (double elevation : {60.0, 10.0, 2.0}) {
    const glm::dvec3 sun = sun_at(elevation);
    const double e1 = luminance_of_linear_srgb(single->irradiance(0.0, sun)->horizontal_lux);
    const double em = luminance_of_linear_srgb(multiple->irradiance(0.0, sun)->horizontal_lux);
    const double ef = luminance_of_linear_srgb(finer->irradiance(0.0, sun)->horizontal_lux);
    std::printf(
        "sun %2.0f deg: single %.1f lux, with multiple scattering %.1f lux (share %.1f %%),"
        " 2x nodes %+.2f %%\n",
        elevation, e1, em, 100.0 * (em - e1) / em, 100.0 * (ef - em) / em);
    EXPECT_GT(em, e1);
    EXPECT_NEAR(ef, em, 0.02 * em);  // regression guard
  }
}

TEST(SkyLight, Cost) {
  const SkyLightOptions o;  // the defaults
  const Result<SkyLight> sky = SkyLight::create(earth_preset(), o);
  ASSERT_TRUE(sky.ok()) << sky.message();
  constexpr int kCalls = 5;
  const auto begin = std::chrono::steady_clock::now();
  double sum = 0.0;
  for (int i = 0; i < kCalls; ++i) {
    sum += sky->irradiance(100.0, sun_at(10.0 + i))->horizontal_lux.y;
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count() /
      kCalls;
  std::printf("SkyLight: create %.0f ms, irradiance %.2f ms per call (defaults)\n",
              1e3 * sky->build_seconds(), ms);
  EXPECT_GT(sum, 0.0);
  EXPECT_LT(ms, 500.0);  // regression guard
}

TEST(SkyLight, RejectsBadInput) {
  SkyLightOptions bad;
  bad.zenith_nodes = 1;
  const Result<SkyLight> r = SkyLight::create(earth_preset(), bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("zenith_nodes"), std::string::npos);
  bad = SkyLightOptions{};
  bad.view_samples = 0;
  EXPECT_FALSE(SkyLight::create(earth_preset(), bad).ok());
  const Result<SkyLight> sky = SkyLight::create(earth_preset(), fast_sky(false));
  ASSERT_TRUE(sky.ok());
  EXPECT_FALSE(sky->irradiance(-5.0, kZenith).ok());
  EXPECT_FALSE(sky->irradiance(0.0, glm::dvec3(0.0)).ok());
}

}  // namespace
}  // namespace atmosphere
