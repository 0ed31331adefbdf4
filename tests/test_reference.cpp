// The reference integrator against closed forms and physical properties.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "atmosphere/phase.h"
#include "atmosphere/reference.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

constexpr double kBottom = 6360e3;
constexpr double kTop = 6420e3;
constexpr double kSigma = 1.0 / 60e3;  // optical depth 1 over the 60 km shell
constexpr double kSun = 1.5;           // W m^-2 nm^-1 at every wavelength

// A shell of constant density: the case with closed forms.
AtmosphereParams constant_shell() {
  AtmosphereParams p;
  p.bottom_radius_m = kBottom;
  p.top_radius_m = kTop;
  p.rayleigh = RayleighMedium{SpectrumSpec::constant(kSigma), DensityProfile::constant()};
  p.solar_irradiance = SpectrumSpec::constant(kSun);
  return p;
}

ReferenceOptions few_wavelengths(int view_samples = 256) {
  ReferenceOptions o;
  o.wavelengths_nm = {440.0, 550.0, 680.0};
  o.view_samples = view_samples;
  return o;
}

const glm::dvec3 kUp(0.0, 0.0, 1.0);

TEST(Reference, SunBehindTheCameraOnTheSameVertical) {
  // Camera on the ground looking up, sun at the zenith: a sample at height s sees
  // sunlight through (L - s) and is seen through s, so every sample contributes
  // exp(-sigma L): L = E sigma p(1) L exp(-sigma L), exactly for any node count
  // (constant density makes every column exact).
  const ReferenceIntegrator ref(constant_shell(), few_wavelengths(7));
  const RayResult ray = ref.trace({0, 0, kBottom}, kUp, kUp);
  const double length = kTop - kBottom;
  const double expected = kSun * kSigma * rayleigh_phase(1.0) * length * std::exp(-kSigma * length);
  for (double l : ray.radiance) EXPECT_NEAR(l, expected, 1e-12 * expected);
  for (double t : ray.transmittance) EXPECT_NEAR(t, std::exp(-1.0), 1e-12);
}

TEST(Reference, LookingDownIntoTheSunlitShellConvergesToTheClosedForm) {
  // Camera at the top looking down, sun at the zenith (back-scatter, nu = -1): a
  // sample at depth s is lit through s and seen through s, so
  // L = E sigma p(-1) (1 - exp(-2 sigma L)) / (2 sigma). The quadrature is second
  // order: the error at n is about C / n^2 with C measured from two coarse runs,
  // and the fine run must stay within that prediction (with a factor 2 margin).
  AtmosphereParams p = constant_shell();
  const double length = kTop - kBottom;
  const double expected = kSun * kSigma * rayleigh_phase(-1.0) *
                          (1.0 - std::exp(-2.0 * kSigma * length)) / (2.0 * kSigma);
  auto error = [&](int n) {
    ReferenceOptions o = few_wavelengths(n);
    o.ground = false;
    const RayResult ray = ReferenceIntegrator(p, o).trace({0, 0, kTop}, -kUp, kUp);
    return ray.radiance[1] - expected;
  };
  const double e32 = error(32), e64 = error(64), e256 = error(256);
  EXPECT_NEAR(std::log2(e32 / e64), 2.0, 0.2);
  const double predicted = std::abs(e64) * (64.0 * 64.0) / (256.0 * 256.0);
  EXPECT_LE(std::abs(e256), 2.0 * predicted);
  EXPECT_LT(std::abs(e256) / expected, 1e-4);
}

TEST(Reference, NoRadianceWhereNothingScatters) {
  AtmosphereParams p;
  p.ozone = OzoneMedium{SpectrumSpec::constant(1e-5), DensityProfile::tent(25e3, 15e3)};
  const ReferenceIntegrator ref(p, few_wavelengths());
  const glm::dvec3 sun = direction_from_angles(radians(30.0), 0.0);
  for (double elevation : {-30.0, 0.0, 10.0, 80.0}) {
    const RayResult ray =
        ref.trace({0, 0, kBottom + 10.0}, direction_from_angles(radians(elevation), 1.0), sun);
    for (size_t i = 0; i < ray.radiance.size(); ++i) {
      EXPECT_EQ(ray.radiance[i], 0.0);
      if (elevation > 0.0) {
        EXPECT_LT(ray.transmittance[i], 1.0);  // ozone still absorbs
      }
    }
  }
}

TEST(Reference, GroundWithoutAnAtmosphereIsLambertian) {
  AtmosphereParams p;
  p.ground_albedo = SpectrumSpec::constant(0.3);
  p.solar_irradiance = SpectrumSpec::constant(kSun);
  const ReferenceIntegrator ref(p, few_wavelengths());
  const double elevation = radians(40.0);
  const RayResult ray =
      ref.trace({0, 0, kBottom + 1000.0}, -kUp, direction_from_angles(elevation, 0.0));
  EXPECT_TRUE(ray.meets_ground);
  for (double l : ray.radiance) EXPECT_NEAR(l, 0.3 / kPi * kSun * std::sin(elevation), 1e-12);
}

TEST(Reference, SunDiskRadianceIsIrradianceOverSolidAngle) {
  AtmosphereParams p = constant_shell();
  const ReferenceIntegrator ref(p, few_wavelengths());
  const double solid_angle = 2.0 * kPi * (1.0 - std::cos(p.sun_angular_radius_rad));
  // From 100 km up nothing lies between the camera and the sun.
  const RayResult space = ref.trace({0, 0, kBottom + 100e3}, kUp, kUp);
  EXPECT_NEAR(space.sun_radiance[0], kSun / solid_angle, 1e-9 * kSun / solid_angle);
  EXPECT_EQ(space.radiance[0], 0.0);
  // From the ground it is dimmed by the vertical transmittance.
  const RayResult ground = ref.trace({0, 0, kBottom}, kUp, kUp);
  EXPECT_NEAR(ground.sun_radiance[0], kSun / solid_angle * std::exp(-1.0), 1e-6);
  // Just outside the disk there is none.
  const glm::dvec3 beside = direction_from_angles(kPi / 2 - 2.0 * p.sun_angular_radius_rad, 0.0);
  EXPECT_EQ(ref.trace({0, 0, kBottom}, beside, kUp).sun_radiance[0], 0.0);
}

TEST(Reference, PlanetShadowAfterSunset) {
  const AtmosphereParams p = earth_preset();
  const ReferenceIntegrator ref(p, few_wavelengths());
  const glm::dvec3 camera(0, 0, kBottom + 1.0);
  auto zenith = [&](double sun_elevation_deg) {
    return ref.trace(camera, kUp, direction_from_angles(radians(sun_elevation_deg), 0.0))
        .radiance[1];
  };
  // At -10 degrees the shadow at the zenith reaches R (1/cos 10 - 1) = 98 km,
  // above the 60 km top: the whole vertical is in the planet's shadow.
  EXPECT_EQ(zenith(-10.0), 0.0);
  // At -4 degrees the shadow reaches 15.5 km; above it the sky is still lit.
  EXPECT_GT(zenith(-4.0), 0.0);
  EXPECT_LT(zenith(-4.0), 0.1 * zenith(4.0));
}

TEST(Reference, SymmetricAboutTheSunsVerticalPlane) {
  ReferenceOptions o = few_wavelengths(64);
  o.shadow_samples = 32;
  const ReferenceIntegrator ref(earth_preset(), o);
  SkyView view;
  view.camera.model = CameraModel::kFisheye;
  view.camera.width = view.camera.height = 16;
  view.sun_elevation_rad = radians(20.0);
  view.sun_azimuth_rad = 0.0;  // the sun in the x-z plane: the image's vertical axis
  const Image image = ref.render(view);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 8; ++x) {
      const glm::vec4 a = image.at(x, y), b = image.at(15 - x, y);
      EXPECT_NEAR(a.g, b.g, 1e-5f * std::max(a.g, 1e-3f)) << x << "," << y;
      EXPECT_EQ(a.a, b.a);
    }
  }
}

TEST(Reference, DeterministicWhateverTheThreadCount) {
  ReferenceOptions o = few_wavelengths(32);
  o.shadow_samples = 16;
  SkyView view;
  view.camera.model = CameraModel::kEquirect;
  view.camera.width = 12;
  view.camera.height = 6;
  o.threads = 1;
  ReferenceCost cost;
  const Image one = ReferenceIntegrator(earth_preset(), o).render(view, &cost);
  o.threads = 2;
  const Image two = ReferenceIntegrator(earth_preset(), o).render(view);
  for (size_t i = 0; i < one.pixels.size(); ++i) EXPECT_EQ(one.pixels[i], two.pixels[i]);
  EXPECT_EQ(cost.view_samples, 12u * 6u * 32u - 0u * 0u);
  EXPECT_GT(cost.shadow_samples, 0u);
  EXPECT_GT(cost.samples_per_second(), 0.0);
}

TEST(Reference, ConvergesWithSampleCountAtSunset) {
  // A horizon ray at sunset is the hardest case: long paths through the aerosol
  // layer for both the view and the shadow rays. Each doubling of the node count
  // must shrink the change by at least 2.5x (second order gives 4x), and the
  // default counts' estimated error (Richardson, (Q_n - Q_2n) / 3) is below 0.5%.
  const AtmosphereParams p = earth_preset();
  const glm::dvec3 camera(0, 0, kBottom + 10.0);
  const glm::dvec3 sun = direction_from_angles(radians(2.0), 0.0);
  const glm::dvec3 view = direction_from_angles(radians(1.0), radians(30.0));
  auto radiance = [&](int view_n, int shadow_n) {
    ReferenceOptions o = few_wavelengths(view_n);
    o.shadow_samples = shadow_n;
    return ReferenceIntegrator(p, o).trace(camera, view, sun).radiance[0];
  };
  const ReferenceOptions defaults;
  const double a = radiance(64, 512), b = radiance(128, 512), c = radiance(256, 512),
               d = radiance(512, 512);
  EXPECT_GT(std::abs(a - b) / std::abs(b - c), 2.5);
  EXPECT_GT(std::abs(b - c) / std::abs(c - d), 2.5);
  const double s1 = radiance(512, 32), s2 = radiance(512, 64), s3 = radiance(512, 128),
               s4 = radiance(512, 256);
  EXPECT_GT(std::abs(s1 - s2) / std::abs(s2 - s3), 2.5);
  EXPECT_GT(std::abs(s2 - s3) / std::abs(s3 - s4), 2.5);
  const double view_error =
      std::abs(radiance(defaults.view_samples, 512) - radiance(2 * defaults.view_samples, 512)) /
      3.0;
  const double shadow_error = std::abs(radiance(512, defaults.shadow_samples) -
                                       radiance(512, 2 * defaults.shadow_samples)) /
                              3.0;
  EXPECT_LT((view_error + shadow_error) / d, 5e-3);
}

TEST(Reference, FogFreeResultsAreUnchangedBitForBit) {
  // Values computed by the integrator before the fog medium, finite segments and
  // scenes were added (commit 3fa47d1, this toolchain's libm), compared exactly:
  // every term the fog brings is +0 without a fog medium, and a GL fog mode
  // leaves trace() and the sky alone.
  ReferenceOptions o = few_wavelengths(64);
  o.shadow_samples = 32;
  struct Expected {
    double elevation_deg, azimuth_rad, sun_elevation_deg;
    bool meets_ground;
    double radiance[3], sun_radiance[3], transmittance[3];
  };
  const Expected rays[] = {
      {1.0,
       0.5,
       2.0,
       false,
       {0x1.25567b1c9499p-7, 0x1.071fc77c6ad9cp-3, 0x1.73f12ef53e8c2p-2},
       {0.0, 0.0, 0.0},
       {0x1.22ebb7c82624dp-10, 0x1.49224001fd775p-5, 0x1.cb10f94271ccp-3}},
      {-10.0,
       0.3,
       30.0,
       true,
       {0x1.0e9530b3c45c2p-6, 0x1.6ee493ddd66bbp-6, 0x1.58a6796cc2759p-6},
       {0.0, 0.0, 0.0},
       {0x1.fee53c8d4cffep-1, 0x1.ff786b9be3037p-1, 0x1.ffb2e07448613p-1}},
      {60.0,
       0.0,
       60.0,
       false,
       {0x1.284fb0bc64affp-4, 0x1.be45d773f2e25p-5, 0x1.28917a5dab814p-5},
       {0x1.25701e14dbd83p+14, 0x1.665026194adcep+14, 0x1.3c0f2e55acaf7p+14},
       {0x1.76a2e0c99589dp-1, 0x1.b38b199d0655p-1, 0x1.dc66b452eb13fp-1}},
  };
  const struct {
    int x, y;
    glm::vec4 rgba;
  } pixels[] = {
      {3, 0, {0x1.1d73f4p+9f, 0x1.6fa6fep+9f, 0x1.10eb3p+10f, 1.0f}},
      {0, 1, {0x1.8f5ea8p+10f, 0x1.e807f8p+10f, 0x1.43a858p+11f, 1.0f}},
      {6, 3, {0x1.ea59cap+8f, 0x1.399158p+8f, 0x1.291deap+7f, 1.0f}},
  };
  AtmosphereParams gl_fog = earth_preset();
  gl_fog.fog = FogParams{};  // FogMode::kExp
  gl_fog.fog->density_per_m = 1e-3;
  for (const AtmosphereParams& p : {earth_preset(), gl_fog}) {
    const ReferenceIntegrator ref(p, o);
    const glm::dvec3 camera(0, 0, kBottom + 10.0);
    for (const Expected& e : rays) {
      const RayResult ray =
          ref.trace(camera, direction_from_angles(radians(e.elevation_deg), e.azimuth_rad),
                    direction_from_angles(radians(e.sun_elevation_deg), e.azimuth_rad));
      EXPECT_EQ(ray.meets_ground, e.meets_ground);
      for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(ray.radiance[i], e.radiance[i]) << e.elevation_deg << " " << i;
        EXPECT_EQ(ray.sun_radiance[i], e.sun_radiance[i]) << e.elevation_deg << " " << i;
        EXPECT_EQ(ray.transmittance[i], e.transmittance[i]) << e.elevation_deg << " " << i;
      }
    }
    SkyView view;
    view.camera.model = CameraModel::kEquirect;
    view.camera.width = 8;
    view.camera.height = 4;
    view.sun_elevation_rad = radians(10.0);
    ReferenceCost cost;
    const Image image = ref.render(view, &cost);
    for (const auto& px : pixels) EXPECT_EQ(image.at(px.x, px.y), px.rgba) << px.x << "," << px.y;
    EXPECT_EQ(cost.view_samples, 2048u);
    EXPECT_EQ(cost.shadow_samples, 66048u);
  }
}

}  // namespace
}  // namespace atmosphere
